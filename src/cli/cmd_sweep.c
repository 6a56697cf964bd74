/* wagonsim sweep: a cartesian parameter sweep over scenario keys (include/wagonsim/sweep.h), and
 * wagonsim merge: joining the outputs of its shards. */
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "core/text.h"
#include "wagonsim/analytic.h"
#include "wagonsim/outfile.h"
#include "wagonsim/scenario.h"
#include "wagonsim/spectrum.h"
#include "wagonsim/sweep.h"

/* FNV-1a 64 of a file's bytes: the sweep's identity changes when the scenario file does. */
static int file_hash(const char *path, uint64_t *h) {
    FILE *fp = ws_open_regular(path);
    if (!fp) return -1;
    uint64_t x = 1469598103934665603ULL;
    int c;
    while ((c = fgetc(fp)) != EOF) x = (x ^ (uint64_t)(unsigned char)c) * 1099511628211ULL;
    fclose(fp);
    *h = x;
    return 0;
}

/* SIGINT / SIGTERM: no new case starts, the running ones finish and are kept, exit 130 / 143. The
 * only global: the flag a signal handler sets. */
static volatile int stop_signal;
static void on_signal(int sig) { stop_signal = sig; }

typedef struct progress_ctx {
    int tty;         /* stderr is a terminal: rewrite one line */
    double last;     /* wall time of the last line, s */
    long last_done;  /* cases done at the last line */
} progress_ctx;

static double now_s(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void progress(const ws_sweep_progress *p, void *ctx) {
    progress_ctx *c = ctx;
    double t = now_s();
    int end = p->done == p->total;
    /* a terminal: at most 10 lines a second; a log file: every 10 % of the cases */
    if (!end && (c->tty ? t - c->last < 0.1 : (p->done - c->last_done) * 10 < p->total)) return;
    c->last = t;
    c->last_done = p->done;
    char eta[32];
    if (isnan(p->eta)) snprintf(eta, sizeof eta, "?");
    else snprintf(eta, sizeof eta, "%.1f s", p->eta);
    fprintf(stderr, "%ssweep: %ld/%ld cases done (%ld resumed), %ld failed, %.1f s elapsed, ETA %s%s",
            c->tty ? "\r" : "", p->done, p->total, p->skipped, p->failed, p->elapsed, eta,
            c->tty && !end ? "   " : "\n");
}

/* Which ways the cases' steady curves turn (ws_scenario_steady_turn), as bits: 1 some turn right,
 * 2 some turn left, 4 some are tangent; 8: too many combinations to tell. Only the axes over keys
 * that can change it (track.direction, track.radius, track.sections...) are combined; a
 * combination the scenario refuses is a bad_input case and counts for nothing. */
static int case_turns(const ws_scenario *base, const ws_sweep_axis *axes, int naxes) {
    int rel[WS_SWEEP_MAX_AXES], nrel = 0;
    long combos = 1;
    for (int a = 0; a < naxes; a++)
        if (strcmp(axes[a].key, "track.direction") == 0 || strcmp(axes[a].key, "track.radius") == 0 ||
            strncmp(axes[a].key, "track.sections", 14) == 0) {
            rel[nrel++] = a;
            combos *= axes[a].n;
            if (combos > 4096) return 8;
        }
    const int t0 = ws_scenario_steady_turn(base);
    int bits = 0;
    ws_scenario *s = nrel ? malloc(sizeof *s) : NULL;
    if (nrel && !s) return 8;
    for (long c = 0; c < (nrel ? combos : 1); c++) {
        int t = t0;
        if (nrel) {
            *s = *base;
            long q = c, bad = 0;
            for (int r = nrel - 1; r >= 0; r--) {
                const ws_sweep_axis *ax = &axes[rel[r]];
                ws_error e;
                bad |= ws_scenario_set(s, ax->key, ax->value[q % ax->n], "--axis", &e) != WS_OK;
                q /= ax->n;
            }
            if (bad) continue;
            t = ws_scenario_steady_turn(s);
        }
        bits |= t == WS_DIR_RIGHT ? 1 : t == WS_DIR_LEFT ? 2 : 4;
    }
    free(s);
    return bits;
}

/* sweep.txt's notes (ws_sweep.notes): which rail is outer, in words, and the --set overrides. */
static void sweep_notes(const ws_scenario *base, const ws_sweep_axis *axes, int naxes, const cli_common *c, char *b, size_t n) {
    int bits = case_turns(base, axes, naxes);
    size_t o;
    if (bits == 1) o = (size_t)snprintf(b, n, "curve: turns right; outer rail: left, inner rail: right\n");
    else if (bits == 2) o = (size_t)snprintf(b, n, "curve: turns left; outer rail: right, inner rail: left\n");
    else if (bits == 4 || bits == 0) o = (size_t)snprintf(b, n, "curve: none (tangent track); y + left\n");
    else o = (size_t)snprintf(b, n, "curve: varies over the cases (%s); y + left\n",
                              bits & 8 ? "too many axis combinations to tell" : (bits & 3) == 3 ? "it turns right in some, left in others" : "some are on tangent track");
    if (c->nsets == 0 && o < n) o += (size_t)snprintf(b + o, n - o, "set: none\n");
    for (int i = 0; i < c->nsets && o < n; i++) o += (size_t)snprintf(b + o, n - o, "set: %s\n", c->sets[i]);
}

int cmd_sweep(int argc, char **argv) {
    const char *out = NULL, *jopt = "1", *shard = "1/1", *stdname = "gb5599", *seedopt = NULL;
    int analytic = 0, quiet = 0, rigid = 0, logs = 0, no_cache = 0;
    const cli_opt opts[] = {
        {"--axis", "KEY=FROM:TO:STEP|v1,v2,...", "a sweep axis over a scenario key (repeatable; units allowed)", NULL, NULL},
        {"-j", "N", "worker threads (default 1; results are identical for any N)", &jopt, NULL},
        {"-o", "DIR", "output directory (required; rerun the same command to resume)", &out, NULL},
        {"--shard", "K/N", "run only the K-th of N disjoint slices (1 <= K <= N; case % N == K-1)", &shard, NULL},
        {"--analytic", NULL, "evaluate each case with the quasi-static model (default: the multibody run)", NULL, &analytic},
        {"--rigid", NULL, "multibody run with the paper's assumptions (rigid suspension)", NULL, &rigid},
        {"--seeds", "N", "multibody run: every case on N seeds of the irregularity (track.irregularity.seed .. + N-1), the worst kept", &seedopt, NULL},
        {"--logs", NULL, "multibody run: keep each case's run log as DIR/logs/cNNNNNNN.csv", NULL, &logs},
        {"--quiet", NULL, "no progress line on stderr", NULL, &quiet},
        {"--no-cache", NULL, "build the contact tables, neither reading nor writing the table cache (or WAGONSIM_CACHE=off)", NULL, &no_cache},
        CLI_STANDARD_OPT(stdname),
    };
    const int nopts = (int)(sizeof opts / sizeof opts[0]);
    /* --axis repeats, which cli_parse's last-one-wins options do not: take them out first. */
    const char *axes_txt[WS_SWEEP_MAX_AXES];
    int naxes = 0;
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    if (!rest) return cli_failf(WS_EINTERNAL, "sweep: out of memory");
    int nrest = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        if (i > 0 && strcmp(a, "--axis") == 0) {
            if (i + 1 >= argc) { free(rest); return cli_failf(WS_EINPUT, "sweep: --axis needs KEY=VALUES"); }
            v = argv[++i];
        } else if (i > 0 && strncmp(a, "--axis=", 7) == 0) {
            v = a + 7;
        }
        if (v) {
            if (naxes >= WS_SWEEP_MAX_AXES) { free(rest); return cli_failf(WS_EINPUT, "sweep: --axis: at most %d axes", WS_SWEEP_MAX_AXES); }
            axes_txt[naxes++] = v;
        } else {
            rest[nrest++] = argv[i];
        }
    }
    cli_common c;
    const cli_opt *popts = opts + 1; /* --axis is handled above */
    int rc = cli_parse("sweep", nrest, rest, popts, nopts - 1, 1, 0, &c);
    free(rest);
    if (rc) return WS_EINPUT;
    if (c.help) {
        cli_print_help("sweep", "SCENARIO --axis KEY=RANGE [--axis ...] -o DIR [--analytic | --rigid] [--seeds N] [--logs] [-j N] [--shard K/N] [--no-cache]",
                       "Evaluates every combination of the axis values (axis 1 outermost, the last fastest)\n"
                       "with the multibody run (one contact set per thread, rebuilt only when a case's\n"
                       "profiles, gauge, materials or friction differ), or the quasi-static model (--analytic).\n"
                       "Each finished case is appended to DIR/cases.log with a checksum; a rerun of the same\n"
                       "command skips finished cases. DIR/results.csv: case, the axis values (SI; names for enum keys),\n"
                       "UN1..4, dPP1..4, y1..4 (steady means over the curve), QP_max, dPP_max, H_max (largest\n"
                       "over the run), QP_limit, dPP_limit, H_limit (the standard's for the case's radius, speed\n"
                       "and static axle load; empty where it gives none), verdict (ok|over|none: the indices the\n"
                       "runner computes against them), status (ok|bad_input|failed); the analytic model leaves\n"
                       "y, QP_max and H_max empty. Exit 3 when a case did not succeed.\n"
                       "--seeds N (a synthesised irregularity, track.irregularity.spectrum): each case runs on\n"
                       "the seeds seed .. seed+N-1 in order; the row holds the worst (largest QP_max, dPP_max,\n"
                       "H_max, dPP; UN and y of the largest magnitude), then seeds, QP_max_mean, dPP_max_mean,\n"
                       "H_max_mean (means of the per-seed largest values) and QP_max_seed, dPP_max_seed,\n"
                       "H_max_seed (the seed of each largest). A failed seed fails the case. --logs keeps\n"
                       "DIR/logs/cNNNNNNN-sSEED.csv. Default: one run per case, as the scenario says.\n"
                       "Shards: wagonsim merge DIR1 DIR2 ... -o OUT joins their outputs.",
                       opts, nopts, 1, 0);
        return 0;
    }
    if (c.npos != 1) return cli_failf(WS_EINPUT, "sweep: expected one scenario file (see wagonsim sweep --help)");
    if (!out) return cli_failf(WS_EINPUT, "sweep: -o DIR is required");
    if (naxes == 0) return cli_failf(WS_EINPUT, "sweep: give at least one --axis KEY=FROM:TO:STEP or KEY=v1,v2,...");
    if (analytic && (rigid || logs)) return cli_failf(WS_EINPUT, "sweep: --rigid and --logs are for the multibody run, not --analytic");
    long nj, lk, ln, nseeds = 0;
    if (cli_int("sweep", "-j", jopt, 1, 1024, &nj)) return WS_EINPUT;
    if (seedopt && cli_int("sweep", "--seeds", seedopt, 1, 1000, &nseeds)) return WS_EINPUT;
    if (seedopt && analytic) return cli_failf(WS_EINPUT, "sweep: --seeds is for the multibody run: the quasi-static model (--analytic) is of design track");
    if (cli_int_pair("sweep", "--shard", shard, '/', "K/N", 1, WS_SWEEP_MAX_CASES, &lk, &ln)) return WS_EINPUT;
    if (lk > ln) return cli_failf(WS_EINPUT, "sweep: --shard '%s': expected K/N with 1 <= K <= N (Slurm: --array=1-N)", shard);
    int sk = (int)lk, sn = (int)ln;

    static ws_scenario s;
    static ws_standard st;
    ws_error e;
    if (ws_scenario_load(c.pos[0], c.sets, c.nsets, &s, &e)) return cli_fail(&e);
    if (!analytic) cli_plausible_step("sweep", &s); /* the base's: an axis may change either */
    if (ws_standard_load(stdname, &st, &e)) return cli_fail(&e);
    if (cli_output_scenario("sweep", "-o", out, 1, &s, st.file)) return WS_EINPUT;
    if (analytic && ws_qs_curve_supported(&s, "sweep --analytic", &e)) return cli_fail(&e);
    ws_sweep_axis axes[WS_SWEEP_MAX_AXES];
    int nparsed = 0;
    rc = WS_OK;
    for (; nparsed < naxes; nparsed++)
        if ((rc = ws_sweep_axis_parse(&s, axes_txt[nparsed], &axes[nparsed], &e)) != WS_OK) break;
    for (int a = 0; !rc && a < nparsed; a++)
        for (int b = 0; b < a; b++)
            if (strcmp(axes[a].key, axes[b].key) == 0) { rc = ws_error_set(&e, WS_EINPUT, "--axis %s given twice", axes[a].key); break; }
    if (!rc && nseeds > 1) {
        /* the seeds need a synthesised irregularity in the scenario or from an axis, and are not an axis too */
        int spec_axis = 0;
        for (int a = 0; a < nparsed; a++) {
            if (strcmp(axes[a].key, "track.irregularity.seed") == 0)
                rc = ws_error_set(&e, WS_EINPUT, "sweep: --seeds and --axis track.irregularity.seed do not go together (one or the other)");
            spec_axis |= strcmp(axes[a].key, "track.irregularity.spectrum") == 0;
        }
        if (!rc && (s.irr_file[0] || (s.irr_spectrum == WS_SPEC_NONE && !spec_axis)))
            rc = ws_error_set(&e, WS_EINPUT, "sweep: --seeds %ld: %s has %s; seeds need track.irregularity.spectrum (e.g. --set track.irregularity.spectrum=fra-5)",
                              nseeds, c.pos[0], s.irr_file[0] ? "a measured irregularity file" : "no track irregularity");
    }

    /* The identity: runner, scenario path and content, --set overrides. */
    char id[8192];
    uint64_t h = 0;
    if (!rc && file_hash(c.pos[0], &h) != 0) rc = ws_error_set(&e, WS_EINPUT, "%s: cannot read", c.pos[0]);
    uint64_t hs = 0; /* the standard's file: its limits are in every row */
    if (!rc && file_hash(st.file, &hs) != 0) rc = ws_error_set(&e, WS_EINPUT, "%s: cannot read", st.file);
    size_t o = (size_t)snprintf(id, sizeof id, "runner=%s scenario=%s fnv1a64=%016llx standard=%s fnv1a64=%016llx",
                                analytic ? "analytic" : rigid ? "sim-rigid" : "sim", c.pos[0], (unsigned long long)h, st.id,
                                (unsigned long long)hs);
    for (int i = 0; i < c.nsets && o < sizeof id; i++) o += (size_t)snprintf(id + o, sizeof id - o, " --set %s", c.sets[i]);
    if (nseeds > 1 && o < sizeof id) o += (size_t)snprintf(id + o, sizeof id - o, " --seeds %ld", nseeds);

    static char notes[CLI_MAX_SETS * 1100 + 512];
    if (!rc) sweep_notes(&s, axes, nparsed, &c, notes, sizeof notes);
    progress_ctx pc = {.tty = isatty(2), .last = 0, .last_done = 0};
    char logdir[4200];
    snprintf(logdir, sizeof logdir, "%s/logs", out);
    ws_case_sim_opts so = {.rigid = rigid, .seeds = (int)nseeds, .logs_dir = logs ? logdir : NULL, .cache = no_cache ? "off" : NULL};
    if (!rc && logs) rc = ws_mkdir_p(logdir, &e);
    ws_sweep sw = {
        .base = &s, .id = id, .naxes = naxes, .axes = axes, .shard_k = sk, .shard_n = sn,
        .threads = (int)nj, .run = analytic ? ws_case_analytic : ws_case_sim, .user = analytic ? NULL : &so,
        .worker_init = analytic ? NULL : ws_case_sim_worker_init, .worker_fini = analytic ? NULL : ws_case_sim_worker_fini,
        .dir = out, .progress = quiet ? NULL : progress, .progress_ctx = &pc, .stop = &stop_signal, .standard = &st,
        .seeds = (int)nseeds, .notes = notes,
    };
    cli_signals(on_signal); /* INT, TERM, HUP, QUIT */
    ws_sweep_progress p = {0};
    long total = rc ? 0 : ws_sweep_ncases(&sw);
    if (!rc && total < 0) rc = ws_error_set(&e, WS_EINPUT, "sweep: more than %ld cases", WS_SWEEP_MAX_CASES);
    if (!rc) rc = ws_sweep_run(&sw, &p, &e);
    cli_signals(SIG_DFL);
    for (int a = 0; a < nparsed; a++) ws_sweep_axis_free(&axes[a]);
    if (rc == WS_SWEEP_STOPPED) {
        fprintf(stderr, "\nwagonsim: sweep stopped by signal %d: %ld of %ld cases done (%ld computed now) and kept in %s/cases.log;"
                        " the same command resumes it\n", stop_signal, p.done, p.total, p.done - p.skipped, out);
        return 128 + stop_signal;
    }
    if (rc) return cli_fail(&e);
    printf("sweep: %ld cases in the sweep, %ld in shard %d/%d: %ld computed, %ld resumed, %ld not ok; %.3f s with %ld thread(s)\n",
           total, p.total, sk, sn, p.done - p.skipped, p.skipped, p.failed, p.elapsed, nj);
    if (!analytic) printf("  multibody runs%s: %ld contact set(s) built\n", rigid ? " (rigid)" : "", (long)so.contact_builds);
    if (nseeds > 1) printf("  every case over %ld seeds of the irregularity (%.0f..%.0f): the worst in the row, the means and the worst seeds after status\n",
                           nseeds, s.irr_seed, s.irr_seed + (double)nseeds - 1);
    if (p.damaged)
        printf("  %s/cases.log: %ld damaged record(s) ignored, their cases computed again\n", out, p.damaged);
    printf("  results: %s/results.csv\n", out);
    if (logs) printf("  run logs: %s/c*.csv\n", logdir);
    return p.failed ? WS_ERUN : 0;
}

int cmd_merge(int argc, char **argv) {
    const char *out = NULL;
    const cli_opt opts[] = {{"-o", "OUT", "output directory for the joined results.csv (required)", &out, NULL}};
    cli_common c;
    if (cli_parse("merge", argc, argv, opts, 1, 0, 0, &c)) return WS_EINPUT;
    if (c.help) {
        cli_print_help("merge", "DIR... -o OUT",
                       "Joins the results.csv of the shard directories of one sweep (wagonsim sweep --shard K/N)\n"
                       "into OUT/results.csv in case order. Refuses shards of different sweeps and an\n"
                       "incomplete set of shards.",
                       opts, 1, 0, 0);
        return 0;
    }
    if (c.npos < 1) return cli_failf(WS_EINPUT, "merge: give the shard directories (see wagonsim merge --help)");
    if (!out) return cli_failf(WS_EINPUT, "merge: -o OUT is required");
    /* OUT is not one of the shards (their results.csv would be overwritten) */
    if (cli_output("merge", "-o", out, 1, c.pos, c.npos)) return WS_EINPUT;
    ws_error e;
    long n;
    if (ws_sweep_merge(c.pos, c.npos, out, &n, &e)) return cli_fail(&e);
    printf("merge: %ld cases from %d director%s into %s/results.csv\n", n, c.npos, c.npos == 1 ? "y" : "ies", out);
    return 0;
}
