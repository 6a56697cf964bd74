/* The multibody case runner of the sweep: -j 1 and -j 2 give the same bytes, each worker builds
 * its contact set once, and a case whose contact differs gets a new set. Short runs: a 110 m
 * track (about 5 s simulated per case at 20 m/s) or run.duration = 0.3 s. Comparisons are exact
 * (cmp of results.csv; counts): the ODE world is deterministic and the same doubles print the
 * same %.17g text. */
#include <unistd.h>

#include "test.h"
#include "wagonsim/outfile.h"
#include "wagonsim/sweep.h"
#include "core/text.h"

static const char *SHORT[] = {"track.tangent=20m", "track.transition=40m", "track.curve=50m", "speed=20m/s"};

static char *slurp(const char *dir) {
    char p[512];
    snprintf(p, sizeof p, "%s/results.csv", dir);
    size_t n;
    return ws_read_file(p, 1 << 24, &n);
}

TEST(threads_same_bytes_one_set_per_worker) {
    static ws_scenario s;
    ws_error e;
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/default.yaml", SHORT, 4, &s, &e) == WS_OK);
    ws_sweep_axis ax;
    CHECK(ws_sweep_axis_parse(&s, "load.cg.y=0,50mm", &ax, &e) == WS_OK);
    char d1[] = "/tmp/ws_swsim_XXXXXX", d2[] = "/tmp/ws_swsim_XXXXXX";
    CHECK(mkdtemp(d1) && mkdtemp(d2));
    char logs[600];
    snprintf(logs, sizeof logs, "%s/logs", d1);
    CHECK(ws_mkdir_p(logs, &e) == WS_OK);
    ws_case_sim_opts o1 = {.logs_dir = logs}, o2 = {0};
    static ws_standard st;
    CHECK(ws_standard_load("gb5599", &st, &e) == WS_OK);
    ws_sweep sw = {.base = &s, .id = "test sim", .naxes = 1, .axes = &ax, .shard_k = 1, .shard_n = 1, .threads = 1,
                   .run = ws_case_sim, .user = &o1, .worker_init = ws_case_sim_worker_init,
                   .worker_fini = ws_case_sim_worker_fini, .dir = d1, .standard = &st};
    ws_sweep_progress p;
    CHECK(ws_sweep_run(&sw, &p, &e) == WS_OK);
    CHECK(p.failed == 0);
    CHECK(o1.contact_builds == 1); /* one set served both cases */
    sw.threads = 2;
    sw.user = &o2;
    sw.dir = d2;
    CHECK(ws_sweep_run(&sw, &p, &e) == WS_OK);
    CHECK(o2.contact_builds == 2); /* one per worker */
    char *a = slurp(d1), *b = slurp(d2);
    CHECK(a && b && strcmp(a, b) == 0);
    /* every column of a simulated row is filled: UN, dPP, y steady; QP_max, dPP_max, H_max; the
     * limits (gb5599 gives all three at R = 350 m) and the verdict */
    CHECK(a && strstr(a, ",,") == NULL);
    CHECK(a && strstr(a, "\n1,0.050000000000000003,") != NULL);
    free(a);
    free(b);
    /* --logs: the per-case run logs */
    for (int i = 0; i < 2; i++) {
        char lp[700];
        snprintf(lp, sizeof lp, "%s/c%07d.csv", logs, i);
        ws_sample_log log;
        CHECK(ws_sample_log_read(lp, &log, &e) == WS_OK);
        CHECK(log.n > 300); /* 100 Hz over more than 3 s */
        ws_sample_log_free(&log);
    }
    ws_sweep_axis_free(&ax);
}

TEST(contact_set_rebuilt_only_when_it_does_not_fit) {
    static ws_scenario s;
    ws_error e;
    const char *sets[] = {"run.duration=0.3s"};
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/default.yaml", sets, 1, &s, &e) == WS_OK);
    ws_case_sim_opts o = {0};
    void *w = ws_case_sim_worker_init(&o, &e);
    CHECK(w != NULL);
    ws_case_result r;
    CHECK(ws_case_sim(&s, &r, &e, w) == WS_OK);
    CHECK(o.contact_builds == 1);
    CHECK(ws_scenario_set(&s, "speed", "15m/s", "test", &e) == WS_OK);
    CHECK(ws_scenario_set(&s, "load.cg.z", "2.2m", "test", &e) == WS_OK);
    CHECK(ws_case_sim(&s, &r, &e, w) == WS_OK);
    CHECK(o.contact_builds == 1); /* speed and load do not change the contact */
    CHECK(isfinite(r.QP_max) && isfinite(r.H_max) && r.dPP_max >= 0);
    CHECK(isnan(r.UN[0])); /* 0.3 s never reaches the curve: no steady means */
    CHECK(ws_scenario_set(&s, "contact.mu", "0.35", "test", &e) == WS_OK);
    CHECK(ws_case_sim(&s, &r, &e, w) == WS_OK);
    CHECK(o.contact_builds == 2); /* friction is part of the set */
    ws_case_sim_worker_fini(w);
}

/* The irregularity's sweep axes apply: a sweep over track.irregularity.scale = 0, 1 and .seed =
 * 1, 2 (FRA class 5) gives a scale-0 row equal byte for byte to the run without irregularity
 * (scale 0 is design track exactly: ws_irr_build makes none), whatever the seed; scale 1 rows
 * differ from it and from each other (another seed, another realisation). Exact comparisons: the
 * runs are deterministic and the rows print %.17g. */
TEST(irregularity_axes_apply) {
    static ws_scenario s;
    ws_error e;
    const char *sets[] = {"track.tangent=20m", "track.transition=40m", "track.curve=50m", "speed=20m/s",
                          "track.irregularity.spectrum=fra-5"};
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/default.yaml", sets, 5, &s, &e) == WS_OK);
    ws_sweep_axis ax[2];
    CHECK(ws_sweep_axis_parse(&s, "track.irregularity.scale=0,1", &ax[0], &e) == WS_OK);
    CHECK(ws_sweep_axis_parse(&s, "track.irregularity.seed=1,2", &ax[1], &e) == WS_OK);
    char d1[] = "/tmp/ws_swsim_XXXXXX";
    CHECK(mkdtemp(d1) != NULL);
    ws_case_sim_opts o = {0};
    ws_sweep sw = {.base = &s, .id = "test irr axes", .naxes = 2, .axes = ax, .shard_k = 1, .shard_n = 1, .threads = 1,
                   .run = ws_case_sim, .user = &o, .worker_init = ws_case_sim_worker_init,
                   .worker_fini = ws_case_sim_worker_fini, .dir = d1};
    ws_sweep_progress p;
    CHECK(ws_sweep_run(&sw, &p, &e) == WS_OK);
    CHECK(p.failed == 0);
    char *a = slurp(d1);
    CHECK(a != NULL);
    if (!a) return;
    /* rows 0..3: (scale, seed) = (0,1), (0,2), (1,1), (1,2); compare from the first result column */
    char *row[4] = {0};
    char *line = strchr(a, '\n');
    for (int i = 0; i < 4 && line; i++) {
        row[i] = line + 1;
        line = strchr(row[i], '\n');
        if (line) *line = 0;
    }
    const char *res[4];
    for (int i = 0; i < 4; i++) {
        const char *c = row[i];
        for (int k = 0; k < 3 && c; k++) c = strchr(c + 1, ','); /* past case, scale, seed */
        res[i] = c;
        CHECK(c != NULL);
    }
    if (res[0] && res[1] && res[2] && res[3]) {
        CHECK(strcmp(res[0], res[1]) == 0); /* scale 0: the seed does nothing */
        CHECK(strcmp(res[0], res[2]) != 0);
        CHECK(strcmp(res[2], res[3]) != 0);
        /* scale 0 equals design track: the same case without any irregularity */
        static ws_scenario d;
        /* with the step and rails the irregular base runs with (1 ms, 32 MN/m: src/input/scenario.c),
           which every case keeps */
        const char *dsets[] = {"track.tangent=20m", "track.transition=40m", "track.curve=50m", "speed=20m/s", "run.dt=1ms",
                               "track.rail_ky=32MN/m"};
        CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/default.yaml", dsets, 6, &d, &e) == WS_OK);
        ws_sweep_axis dx;
        CHECK(ws_sweep_axis_parse(&d, "track.irregularity.scale=0,1", &dx, &e) == WS_OK); /* no spectrum: scale does nothing */
        char d2[] = "/tmp/ws_swsim_XXXXXX";
        CHECK(mkdtemp(d2) != NULL);
        ws_sweep sd = sw;
        sd.base = &d, sd.id = "test design", sd.naxes = 1, sd.axes = &dx, sd.dir = d2;
        CHECK(ws_sweep_run(&sd, &p, &e) == WS_OK);
        char *b = slurp(d2);
        const char *r0 = b ? strchr(b, '\n') : NULL;
        if (r0) r0 = strchr(strchr(r0 + 1, ',') + 1, ','); /* past case, scale */
        const char *r0e = r0 ? strchr(r0, '\n') : NULL;
        CHECK(r0 && r0e && (size_t)(r0e - r0) == strlen(res[0]) && strncmp(r0, res[0], strlen(res[0])) == 0);
        free(b);
        ws_sweep_axis_free(&dx);
    }
    free(a);
    ws_sweep_axis_free(&ax[0]);
    ws_sweep_axis_free(&ax[1]);
}

/* --seeds: a case over N seeds is the worst of the N single runs (each index's largest value and
 * its seed, the means of the per-seed values), exactly; -j 1 and -j 2 give the same bytes; a
 * scenario without a synthesised irregularity is refused. */
TEST(seeds_take_the_worst) {
    static ws_scenario s;
    ws_error e;
    const char *sets[] = {"track.tangent=20m", "track.transition=40m", "track.curve=50m", "speed=20m/s",
                          "track.irregularity.spectrum=fra-5", "track.irregularity.seed=7"};
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/default.yaml", sets, 6, &s, &e) == WS_OK);
    ws_case_sim_opts o1 = {0}, o3 = {.seeds = 3};
    void *w1 = ws_case_sim_worker_init(&o1, &e), *w3 = ws_case_sim_worker_init(&o3, &e);
    CHECK(w1 && w3);
    ws_case_result one[3], all;
    static ws_scenario t;
    for (int k = 0; k < 3; k++) {
        t = s;
        char v[16];
        snprintf(v, sizeof v, "%d", 7 + k);
        CHECK(ws_scenario_set(&t, "track.irregularity.seed", v, "test", &e) == WS_OK);
        CHECK(ws_case_sim(&t, &one[k], &e, w1) == WS_OK);
        CHECK(one[k].seeds == 0 && isnan(one[k].QP_mean));
    }
    CHECK(ws_case_sim(&s, &all, &e, w3) == WS_OK);
    CHECK(all.seeds == 3);
    double qp = -1, dpp = -1, h = -1, qs = 0, ds = 0, hs = 0;
    int kq = -1, kd = -1, kh = -1;
    for (int k = 0; k < 3; k++) {
        if (one[k].QP_max > qp) qp = one[k].QP_max, kq = k;
        if (one[k].dPP_max > dpp) dpp = one[k].dPP_max, kd = k;
        if (one[k].H_max > h) h = one[k].H_max, kh = k;
        qs += one[k].QP_max, ds += one[k].dPP_max, hs += one[k].H_max;
    }
    CHECK(all.QP_max == qp && all.dPP_max == dpp && all.H_max == h);
    CHECK(all.QP_seed == 7 + kq && all.dPP_seed == 7 + kd && all.H_seed == 7 + kh);
    CHECK(all.QP_mean == qs / 3 && all.dPP_mean == ds / 3 && all.H_mean == hs / 3);
    fprintf(stderr, "seeds 7..9: QP_max %.3f %.3f %.3f, dPP_max %.3f %.3f %.3f, H_max %.1f %.1f %.1f kN\n", one[0].QP_max,
            one[1].QP_max, one[2].QP_max, one[0].dPP_max, one[1].dPP_max, one[2].dPP_max, one[0].H_max / 1e3,
            one[1].H_max / 1e3, one[2].H_max / 1e3);
    CHECK(!(one[0].QP_max == one[1].QP_max && one[1].QP_max == one[2].QP_max)); /* the seeds differ */
    for (int i = 0; i < WS_NWS; i++) {
        double m = 0, y = 0;
        for (int k = 0; k < 3; k++) {
            if (fabs(one[k].UN[i]) > fabs(m) || k == 0) m = one[k].UN[i];
            if (fabs(one[k].y[i]) > fabs(y) || k == 0) y = one[k].y[i];
        }
        CHECK(all.UN[i] == m && all.y[i] == y && all.dPP[i] == fabs(m));
    }
    /* the sweep: the same bytes from 1 and 2 threads, with the seed columns */
    ws_sweep_axis ax;
    CHECK(ws_sweep_axis_parse(&s, "load.cg.y=0,50mm", &ax, &e) == WS_OK);
    char d1[] = "/tmp/ws_swsim_XXXXXX", d2[] = "/tmp/ws_swsim_XXXXXX";
    CHECK(mkdtemp(d1) && mkdtemp(d2));
    ws_case_sim_opts oa = {.seeds = 2}, ob = {.seeds = 2};
    ws_sweep sw = {.base = &s, .id = "test seeds", .naxes = 1, .axes = &ax, .shard_k = 1, .shard_n = 1, .threads = 1,
                   .run = ws_case_sim, .user = &oa, .worker_init = ws_case_sim_worker_init,
                   .worker_fini = ws_case_sim_worker_fini, .dir = d1, .seeds = 2};
    ws_sweep_progress p;
    CHECK(ws_sweep_run(&sw, &p, &e) == WS_OK && p.failed == 0);
    sw.threads = 2, sw.user = &ob, sw.dir = d2;
    CHECK(ws_sweep_run(&sw, &p, &e) == WS_OK && p.failed == 0);
    char *a = slurp(d1), *b = slurp(d2);
    CHECK(a && b && strcmp(a, b) == 0);
    CHECK(a && strstr(a, ",status,seeds,QP_max_mean,dPP_max_mean,H_max_mean,QP_max_seed,dPP_max_seed,H_max_seed\n") != NULL);
    CHECK(a && strstr(a, ",ok,2,") != NULL); /* status ok, 2 seeds (no standard: no verdict) */
    free(a);
    free(b);
    ws_sweep_axis_free(&ax);
    /* no synthesised irregularity: refused as bad input */
    CHECK(ws_scenario_set(&s, "track.irregularity.spectrum", "none", "test", &e) == WS_OK);
    CHECK(ws_case_sim(&s, &all, &e, w3) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "track.irregularity.spectrum");
    ws_case_sim_worker_fini(w1);
    ws_case_sim_worker_fini(w3);
}
