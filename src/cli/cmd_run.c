/* wagonsim run: the multibody wagon through the scenario's track. */
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "wagonsim/assess.h"
#include "wagonsim/json.h"
#include "wagonsim/play.h"
#include "wagonsim/run.h"
#include "wagonsim/scenario.h"
#include "wagonsim/sim.h"

static int run_finished(const ws_run_summary *r) { return r->status == WS_OK && r->complete && !r->stopped; }

/* How the run ended, for the verdicts (cli_verdict): a failed run's maxima stop at its onset. */
static cli_end run_end(const ws_run_summary *r) {
    return (cli_end){.finished = run_finished(r), .cause = r->status == WS_ERUN ? r->cause : NULL, .onset = r->onset_found};
}

static void json_extreme(ws_json *j, const char *key, const ws_extreme *e, double limit, const cli_end *end, int index) {
    ws_json_obj_begin(j, key);
    ws_json_num(j, "value", e->value);
    ws_json_num(j, "s", e->s);
    ws_json_num(j, "t", e->t);
    if (e->wheelset >= 1) ws_json_int(j, "wheelset", e->wheelset); /* none: no sample set down */
    if (e->wheelset >= 1 && e->side >= 0) ws_json_str(j, "side", e->side ? "right" : "left");
    ws_json_num(j, "limit", limit);
    ws_json_num(j, "margin", limit - e->value);
    ws_json_str(j, "verdict", e->wheelset >= 1 ? cli_verdict(end, index, e->value, limit) : "n/a");
    ws_json_obj_end(j);
}

/* Compliant rails (track.rail_ky): the largest lateral yield of a rail under a wheel, and of a
 * wheelset's loaded gauge widening (its two rails' yields), against what track is tested to. A rail
 * head's dynamic lateral movement may reach 3 mm in a fastening's fatigue test (Chinese passenger-line
 * fastening specification, Tie Ke Ji Han [2006] 248, s. 5.7.3); good track widens by up to 1/4 in
 * (6.35 mm) of loaded gauge under GRMS loads (US 49 CFR 213.110, table note 2). Beyond them the linear
 * rail is outside what it stands for: read such a run as "the track would not hold", not as a load. */
#define RAIL_YIELD_TESTED 3e-3
#define GAUGE_WIDENING_GOOD 6.35e-3

/* What the run loop hands each sample to: the samples kept for --assess (allocated before the
 * run for every sample it can make, so the loop does not allocate), and the live view. */
typedef struct sample_sink {
    ws_sample_log log;
    int cap;
    int keep;
    ws_play *play;
    ws_sample last; /* the last sample (a failed run's last state) */
    int nlast;      /* samples seen */
} sample_sink;

static int on_sample(void *user, const ws_sample *x) {
    sample_sink *b = user;
    b->last = *x;
    b->nlast++;
    if (b->keep && b->log.n < b->cap) b->log.rows[b->log.n++] = *x;
    if (b->play) {
        int rc = ws_play_sample(b->play, x);
        if (rc != WS_PLAY_CONTINUE) return rc;
    }
    return 0;
}

/* SIGINT / SIGTERM during a run without playback: stop at the next step, keep and close the log,
 * print the summary, exit 130 / 143. The only global: the flag a signal handler sets. */
static volatile int stop_signal;
static void on_signal(int sig) { stop_signal = sig; }

/* "ok" only for a run that reached its end; else "failed" (diverged), "stopped" (a signal or q)
 * or "incomplete". */
static const char *run_status(const ws_run_summary *r) {
    if (r->status != WS_OK) return "failed";
    if (r->stopped) return "stopped";
    return r->complete ? "ok" : "incomplete";
}

static const char *const SIDE[2] = {"left", "right"};

/* {name: value, bogie, side, s}: a largest value and where it occurred. */
static void json_where(ws_json *j, const char *key, const char *name, double v, int bogie, int side, double s) {
    ws_json_obj_begin(j, key);
    ws_json_num(j, name, v);
    if (bogie >= 0) { /* -1: no sample with the wagon set down (v null) */
        ws_json_int(j, "bogie", bogie + 1);
        ws_json_str(j, "side", SIDE[side]);
    }
    ws_json_num(j, "s", s);
    ws_json_obj_end(j);
}

/* The bogie elements' statistics (ws_run_max, ws_element_stats) in the one list that element_json and
 * element_print both write: the largest values, and the stops engaged in the steady curve. */
typedef struct element_max {
    const char *key, *name; /* JSON: "key": {"name": value, bogie, side, s}, or "key": value without a place */
    const char *words;      /* the text's: "<words> <value> <unit>[ (bogie, side, s)]" */
    const char *unit;
    double scale;           /* SI to unit */
    double value, s;        /* SI; carbody arc length, m */
    int bogie, side;        /* 0/1; bogie -1: no sample with the wagon set down; side -1: no place */
} element_max;
#define ELEMENT_NMAX 3
static void element_maxima(const ws_run_max *e, element_max out[ELEMENT_NMAX]) {
    out[0] = (element_max){.key = "side_bearer_max", .name = "force", .words = "largest side bearer force", .unit = "kN",
                           .scale = 1e-3, .value = e->Fsb_max, .s = e->Fsb_s, .bogie = e->Fsb_bogie, .side = e->Fsb_side};
    out[1] = (element_max){.key = "nest_compression_max", .name = "travel", .words = "largest nest compression", .unit = "mm",
                           .scale = 1e3, .value = e->xn_max, .s = e->xn_s, .bogie = e->xn_bogie, .side = e->xn_side};
    out[2] = (element_max){.key = "body_bolster_roll_max", .name = NULL, .words = "body-to-bolster roll up to", .unit = "mrad",
                           .scale = 1e3, .value = e->roll_p_max, .s = NAN, .bogie = -1, .side = -1};
}

/* A stop and the share of the steady window's samples in which it was engaged. */
typedef struct stop_share {
    const char *key;          /* the JSON's "stop" */
    const char *what, *state; /* the text's "<what> <bogie> [<side> ]<state>" */
    int bogie, side;          /* 0/1; side -1: the centre plate (one a bogie) */
    double share;             /* 0..1 */
} stop_share;
#define ELEMENT_NSTOPS 14 /* 2 bogies x (3 stops x 2 sides + the centre plate) */
/* The stops that engaged, bogie by bogie: side bearers, nests and gibs of each side, then the centre plate. */
static int engaged_stops(const ws_element_stats *e, stop_share out[ELEMENT_NSTOPS]) {
    static const struct { const char *key, *what, *state; } kind[3] = {
        {"side bearer solid", "side bearer", "solid"}, {"spring nest solid", "spring nest", "solid"}, {"gib", "gib", "engaged"}};
    int n = 0;
    for (int q = 0; q < 2; q++) {
        const double *v[3] = {e->sb_solid[q], e->n_solid[q], e->gib[q]};
        for (int t = 0; t < 3; t++)
            for (int k = 0; k < 2; k++)
                if (v[t][k] > 0)
                    out[n++] = (stop_share){.key = kind[t].key, .what = kind[t].what, .state = kind[t].state, .bogie = q, .side = k,
                                            .share = v[t][k]};
        if (e->tip[q] > 0)
            out[n++] = (stop_share){.key = "centre plate tipped", .what = "centre plate", .state = "tipped", .bogie = q, .side = -1,
                                    .share = e->tip[q]};
    }
    return n;
}

/* The bogie elements: the largest side bearer force and nest compression, and which stops engaged
 * for how much of the steady curve. */
static void element_json(ws_json *j, const ws_run_summary *r) {
    element_max mx[ELEMENT_NMAX];
    element_maxima(&r->max, mx);
    ws_json_obj_begin(j, "elements");
    for (int i = 0; i < ELEMENT_NMAX; i++) {
        if (mx[i].name) json_where(j, mx[i].key, mx[i].name, mx[i].value, mx[i].bogie, mx[i].side, mx[i].s);
        else ws_json_num(j, mx[i].key, mx[i].value);
    }
    stop_share st[ELEMENT_NSTOPS];
    const int n = engaged_stops(&r->el, st);
    ws_json_arr_begin(j, "stops_in_steady_curve"); /* [{stop, bogie, side, share}] for every stop that engaged */
    for (int i = 0; i < n; i++) {
        ws_json_obj_begin(j, NULL);
        ws_json_str(j, "stop", st[i].key);
        ws_json_int(j, "bogie", st[i].bogie + 1);
        if (st[i].side >= 0) ws_json_str(j, "side", SIDE[st[i].side]);
        ws_json_num(j, "share", st[i].share);
        ws_json_obj_end(j);
    }
    ws_json_arr_end(j);
    ws_json_obj_end(j);
}

/* The same in words. */
static void element_print(const ws_run_summary *r) {
    element_max mx[ELEMENT_NMAX];
    element_maxima(&r->max, mx);
    for (int i = 0; i < ELEMENT_NMAX; i++)
        if (mx[i].name && mx[i].bogie < 0) {
            printf("  bogie elements: none: no sample with the wagon set down\n");
            return;
        }
    printf("  bogie elements: ");
    for (int i = 0; i < ELEMENT_NMAX; i++) {
        printf("%s%s %.1f %s", i ? "; " : "", mx[i].words, mx[i].value * mx[i].scale, mx[i].unit);
        if (mx[i].name) printf(" (bogie %d %s, s = %.1f m)", mx[i].bogie + 1, SIDE[mx[i].side], mx[i].s);
    }
    printf("\n");
    if (r->steady_n == 0) return;
    stop_share st[ELEMENT_NSTOPS];
    const int n = engaged_stops(&r->el, st);
    printf("  stops in the steady curve: %s", n ? "" : "none engaged");
    for (int i = 0; i < n; i++)
        printf("%s%s %d%s%s %s %.0f %%", i ? ", " : "", st[i].what, st[i].bogie + 1, st[i].side >= 0 ? " " : "",
               st[i].side >= 0 ? SIDE[st[i].side] : "", st[i].state, 100 * st[i].share);
    printf("\n");
}

static void run_json_body(ws_json *j0, const ws_run_summary *r, const ws_case_limits *lim, int compliant) {
    ws_json j = *j0; /* a copy written through, then handed back */
    ws_json_str(&j, "status", run_status(r));
    ws_json_bool(&j, "complete", r->complete);
    if (r->status != WS_OK) {
        ws_json_str(&j, "error", r->error);
        ws_json_str(&j, "cause", r->cause);
        if (r->onset_found) { /* where the failure began: "max" stops there */
            ws_json_obj_begin(&j, "onset");
            ws_json_num(&j, "t", r->onset_t);
            ws_json_num(&j, "s", r->onset_s);
            ws_json_str(&j, "what", r->onset);
            ws_json_obj_end(&j);
        }
    }
    ws_json_num(&j, "duration", r->duration);
    ws_json_num(&j, "settle", r->settle);
    ws_json_bool(&j, "settled", r->settled);
    ws_json_int(&j, "steps", r->steps);
    ws_json_num(&j, "dt", r->dt);
    ws_json_num(&j, "wall", r->wall);
    ws_json_num(&j, "rtf", r->rtf);
    ws_json_obj_begin(&j, "steady");
    ws_json_num(&j, "s_from", r->steady_from);
    ws_json_num(&j, "s_to", r->steady_to);
    ws_json_int(&j, "samples", r->steady_n);
    ws_json_num(&j, "wgc_y", r->wgc_y);
    ws_json_num(&j, "wgc_z", r->wgc_z);
    ws_json_arr_begin(&j, "wheelsets");
    for (int i = 0; i < r->nws; i++) {
        const ws_steady_ws *w = &r->steady[i];
        ws_json_obj_begin(&j, NULL);
        ws_json_num(&j, "P_outer", w->P_outer);
        ws_json_num(&j, "P_inner", w->P_inner);
        ws_json_num(&j, "UN", w->UN);
        ws_json_num(&j, "Q_outer", w->Q_outer);
        ws_json_num(&j, "Q_inner", w->Q_inner);
        ws_json_num(&j, "H", w->H);
        ws_json_num(&j, "y", w->y);
        ws_json_num(&j, "aoa", w->aoa);
        ws_json_obj_end(&j);
    }
    ws_json_arr_end(&j);
    ws_json_obj_end(&j);
    ws_json_str(&j, "standard", lim->standard);
    cli_limits_json(&j, "limits", lim);
    /* the largest raw samples against the limits (no filter or window: stricter than assess); a
       failed run's up to its onset ("max_to": "onset"), the failure the verdict on its index */
    ws_json_str(&j, "max_to", r->status == WS_ERUN && r->onset_found ? "onset" : "end");
    ws_json_obj_begin(&j, "max");
    const cli_end end = run_end(r);
    json_extreme(&j, "QP", &r->max.QP, lim->value[WS_LIM_QP], &end, WS_IDX_QP);
    json_extreme(&j, "dPP", &r->max.dPP, lim->value[WS_LIM_DPP], &end, WS_IDX_DPP);
    json_extreme(&j, "H", &r->max.H, lim->value[WS_LIM_H], &end, WS_IDX_H);
    if (compliant) { /* limits of the tested track, not of the standard (RAIL_YIELD_TESTED) */
        json_extreme(&j, "rail_yield", &r->max.ry, RAIL_YIELD_TESTED, &end, -1);
        json_extreme(&j, "gauge_widening", &r->max.gw, GAUGE_WIDENING_GOOD, &end, -1);
    }
    ws_json_obj_end(&j);
    if (r->nws == 4) element_json(&j, r);
    if (r->conical) {
        ws_json_num(&j, "r0", r->r0);
        ws_json_num(&j, "e0", r->e0);
        ws_json_num(&j, "gamma", r->gamma);
        ws_json_num(&j, "klingel_wavelength", r->klingel_wavelength);
    }
    *j0 = j;
}

/* One maximum with its limit, margin and verdict. */
static void print_max(const char *name, const ws_extreme *e, double limit, const char *lim_text, double scale,
                      const char *unit, const cli_end *end, int index) {
    char where[48];
    if (e->wheelset < 1) { /* no sample to take it from: none with the wagon set down (a run.duration
                              shorter than a sample step), or none before a failure's onset */
        printf("  %-5s none: no sample with the wagon set down%s\n", name, end->onset ? " before the failure's onset" : "");
        return;
    }
    if (e->side >= 0) snprintf(where, sizeof where, "wheel %d%s", e->wheelset, e->side ? "R" : "L");
    else snprintf(where, sizeof where, "wheelset %d", e->wheelset);
    printf("  %-5s %9.3f%-3s at %-11s s = %7.1f m", name, e->value * scale, unit, where, e->s);
    if (isnan(limit)) printf("   limit none\n");
    else {
        const char *v = cli_verdict(end, index, e->value, limit);
        printf("   limit %.3f%s (%s), margin %+.3f%s: ", limit * scale, unit, lim_text, (limit - e->value) * scale, unit);
        if (strcmp(v, "failed") == 0) printf("FAILED (%s)\n", end->cause);
        else if (strcmp(v, "n/a") == 0) printf("no verdict (the run %s)\n", end->cause ? "failed" : "did not finish");
        else printf("%s\n", strcmp(v, "over") == 0 ? "OVER" : v);
    }
}

static void print_table(const ws_scenario *s, const ws_run_summary *r, const char *csv, const ws_case_limits *lim,
                        const sample_sink *last) {
    if (s->nsections > 0) /* no track.radius: the section list's smallest radius */
        printf("multibody run: %s (%s, %d track section%s, smallest R = %g m, v = %.2f m/s)\n", s->file, s->vehicle.name, s->nsections,
               s->nsections == 1 ? "" : "s", ws_scenario_case_radius(s), s->speed);
    else printf("multibody run: %s (%s, R = %g m, v = %.2f m/s)\n", s->file, s->vehicle.name, s->radius, s->speed);
    if (s->vehicle.kind == WS_VEHICLE_WAGON) {
        char cargo[96];
        cli_lateral_text(s, s->load_cg_y, cargo, sizeof cargo);
        printf("  cargo %.1f t at y = %+.3f m: %s; z = %.3f m above rail\n", s->load_mass / 1e3, s->load_cg_y + 0.0, cargo, s->load_cg_z);
    }
    printf("  %s: %.2f s simulated in %ld step%s of %g s, %.2f s wall, %.1fx real time\n",
           run_finished(r) ? "complete" : r->status != WS_OK ? "FAILED" : (r->stopped ? "INCOMPLETE (stopped)" : "INCOMPLETE"),
           r->duration, r->steps, r->steps == 1 ? "" : "s", r->dt, r->wall, r->rtf);
    if (r->settle > 0 && r->status != WS_OK && r->steps == 0)
        printf("  failed while settling, %.2f s into it (before the clock started)\n", r->settle);
    else if (r->settle > 0)
        printf("  settled %.2f s before the clock started: %s\n", r->settle,
               r->settled ? "at rest in the frictionless equilibrium" : "NOT at rest yet (cut short by run.settle or the first section's end)");
    else if (s->vehicle.kind == WS_VEHICLE_WAGON)
        printf("  released at the nominal pose (no settling: run.settle = 0, --rigid, or no room on the first section)\n");
    int fin = run_finished(r);
    if (!fin) {
        /* no means over a window the run did not cover whole: where it ended, why, its last state */
        const ws_sample *x = &last->last;
        if (r->status != WS_OK) printf("  failed: %s\n", r->error);
        if (last->nlast > 0) {
            char win[96];
            if (isnan(r->steady_from)) snprintf(win, sizeof win, "no steady window on this track");
            else snprintf(win, sizeof win, "steady window s = %.1f .. %.1f m %s", r->steady_from, r->steady_to,
                          x->s < r->steady_from ? "not reached" : x->s < r->steady_to ? "not completed" : "passed");
            printf("  ended at s = %.1f m, t = %.2f s (%s); last sample:\n", x->s, x->t, win);
            printf("  wheelset   P_left [kN]  P_right [kN]   Q/P left  Q/P right    H [kN]   y [mm]\n");
            for (int i = 0; i < r->nws; i++)
                printf("  %8d  %12.2f  %12.2f  %9.3f  %9.3f  %+8.2f  %+7.2f\n", i + 1, x->P[i][0] / 1e3, x->P[i][1] / 1e3, x->QP[i][0],
                       x->QP[i][1], x->H[i] / 1e3, x->y[i] * 1e3);
        }
    } else if (r->steady_n > 0) {
        const char *on = cli_outer_name(s), *in = cli_inner_name(s);
        printf("  steady means over s = %.1f .. %.1f m (%ld sample%s); outer = %s wheel, inner = %s:\n", r->steady_from, r->steady_to,
               r->steady_n, r->steady_n == 1 ? "" : "s", on, in);
        char ho[32], hi[32], qo[32], qi[32];
        snprintf(ho, sizeof ho, "P_outer (%s) [kN]", on);
        snprintf(hi, sizeof hi, "P_inner (%s) [kN]", in);
        snprintf(qo, sizeof qo, "Q_outer (%s) [kN]", on);
        snprintf(qi, sizeof qi, "Q_inner (%s) [kN]", in);
        printf("  wheelset  %19s  %19s      UN  %19s  %19s  y [mm, + left]  aoa [mrad]\n", ho, hi, qo, qi);
        for (int i = 0; i < r->nws; i++) {
            const ws_steady_ws *w = &r->steady[i];
            printf("  %8d  %19.2f  %19.2f  %+7.4f  %19.2f  %19.2f  %+14.2f  %+10.2f\n", i + 1, w->P_outer / 1e3, w->P_inner / 1e3,
                   w->UN + 0.0, w->Q_outer / 1e3, w->Q_inner / 1e3, w->y * 1e3 + 0.0, w->aoa * 1e3 + 0.0);
        }
    } else if (isnan(r->steady_from)) {
        printf("  no steady means: the track has no steady window (%s)\n", NO_WINDOW_WHY);
    } else {
        printf("  no steady part reached (window s = %.1f .. %.1f m)\n", r->steady_from, r->steady_to);
    }
    ws_case_limits_print(stdout, "  ", lim);
    const cli_end end = run_end(r);
    if (fin) printf("  largest raw samples (no filter or window: stricter than assess):\n");
    else if (r->status == WS_ERUN && r->onset_found)
        printf("  largest raw samples before the failure's onset at s = %.1f m, t = %.2f s: %s\n"
               "  (from there on the samples are the %s itself; no filter or window: stricter than assess):\n",
               r->onset_s, r->onset_t, r->onset, r->cause[0] ? r->cause : "failure");
    else if (r->status == WS_ERUN)
        printf("  largest raw samples up to the end (no onset found: the last samples may be the failure itself):\n");
    else printf("  largest raw samples up to where the run stopped (no filter or window: stricter than assess):\n");
    print_max("Q/P", &r->max.QP, lim->value[WS_LIM_QP], lim->text[WS_LIM_QP], 1, "", &end, WS_IDX_QP);
    print_max("dP/P", &r->max.dPP, lim->value[WS_LIM_DPP], lim->text[WS_LIM_DPP], 1, "", &end, WS_IDX_DPP);
    print_max("|H|", &r->max.H, lim->value[WS_LIM_H], lim->text[WS_LIM_H], 1e-3, " kN", &end, WS_IDX_H);
    if (!isinf(s->rail_ky)) {
        printf("  compliant rails (%g MN/m per wheel): a rail's lateral yield under a wheel and a wheelset's loaded gauge widening,\n"
               "  against the track's limits, not the standard's (beyond them the linear rail is out of its range: the track would not hold):\n",
               s->rail_ky / 1e6);
        print_max("yield", &r->max.ry, RAIL_YIELD_TESTED, "a rail head's dynamic movement in a fastening test", 1e3, " mm", &end, -1);
        print_max("gauge", &r->max.gw, GAUGE_WIDENING_GOOD, "loaded gauge widening of good track", 1e3, " mm", &end, -1);
    }
    if (r->nws == 4) element_print(r);
    if (r->conical)
        printf("  conical wheelset: r0 = %.4f m, e0 = %.4f m, gamma = %.4f: Klingel wavelength %.3f m\n", r->r0, r->e0, r->gamma, r->klingel_wavelength);
    if (csv) printf("  log: %s\n", csv);
}

int cmd_run(int argc, char **argv) {
    const char *out = NULL, *rate = NULL, *pace = NULL;
    const char *stdname = "gb5599";
    int quiet = 0, rigid = 0, assess = 0, play = 0, no_cache = 0, elements = 0;
    const cli_opt opts[] = {
        {"-o", "FILE", "write the run log (CSV, columns in docs/outputs.md)", &out, NULL},
        {"--rate", "HZ", "output sample rate (default: the scenario's run.rate)", &rate, NULL},
        {"--quiet", NULL, "no progress bar", NULL, &quiet},
        {"--rigid", NULL, "the paper's assumptions: rigid suspension, load-sharing freedoms kept", NULL, &rigid},
        {"--elements", NULL, "the log gets the bogie elements' forces, travels and stops too (docs/outputs.md)", NULL, &elements},
        {"--assess", NULL, "assess the run's samples (in memory) against a standard, as wagonsim assess does", NULL, &assess},
        {"--standard", "NAME|FILE", "limits of gb5599 or en14363, or a .yaml file (default gb5599)", &stdname, NULL},
        {"--play", NULL, "show the run live in the terminal (keys: space, + -, e end view, q)", NULL, &play},
        {"--pace", "real|max|X", "with --play: real time (default), as fast as it computes, or X times real time", &pace, NULL},
        {"--no-cache", NULL, "build the contact tables, neither reading nor writing the table cache (or WAGONSIM_CACHE=off)", NULL, &no_cache},
    };
    const int nopts = (int)(sizeof opts / sizeof opts[0]);
    cli_common c;
    if (cli_parse("run", argc, argv, opts, nopts, 1, 1, &c)) return WS_EINPUT;
    if (c.help) {
        cli_print_help("run", "SCENARIO [--set KEY=VALUE]... [-o out.csv [--elements]] [--rate 200Hz] [--assess [--standard gb5599|en14363]] [--json] [--quiet] [--play [--pace real|max|X]] [--no-cache]",
                       "Runs the multibody wagon (ODE) through the scenario's track at constant speed and\n"
                       "prints steady means over the circular curve and the maxima. --assess also assesses\n"
                       "the samples (Q/P, dP/P, H, Nadal with delta 70 deg, mu 0.3; limits for the log's\n"
                       "smallest radius; see wagonsim assess); with --json under \"assessment\".\n"
                       "Exit 3 when the run fails.",
                       opts, nopts, 1, 1);
        return 0;
    }
    if (c.npos != 1) return cli_failf(WS_EINPUT, "run: expected one scenario file (see wagonsim run --help)");
    if (elements && !out) return cli_failf(WS_EINPUT, "run: --elements goes with -o FILE (it adds columns to the log)");
    double hz = 0;
    if (cli_quantity_in("run", "--rate", rate, WS_DIM_FREQUENCY, 0, 1e4, CLI_GT, &hz)) return WS_EINPUT;
    double pace_x = 1.0;
    if (pace) {
        if (!play) return cli_failf(WS_EINPUT, "run: --pace goes with --play");
        if (strcmp(pace, "real") == 0) pace_x = 1.0;
        else if (strcmp(pace, "max") == 0) pace_x = 0.0;
        else {
            char *end;
            pace_x = strtod(pace, &end);
            if (*end || !(pace_x > 0 && pace_x <= 1e4))
                return cli_failf(WS_EINPUT, "run: --pace '%s': real, max, or a factor X > 0", pace);
        }
    }
    if (play && c.json) return cli_failf(WS_EINPUT, "run: --play and --json do not go together");
    if (play && !(isatty(0) && isatty(1)))
        return cli_failf(WS_EINPUT, "run: --play needs a terminal (use -o FILE and wagonsim replay FILE --frame DIST --dump instead)");
    static ws_scenario s;
    static ws_standard st;
    ws_error e;
    if (ws_scenario_load(c.pos[0], c.sets, c.nsets, &s, &e)) return cli_fail(&e);
    if (ws_standard_load(stdname, &st, &e)) return cli_fail(&e);
    ws_case_limits lim;
    ws_scenario_case_limits(&st, &s, &lim);
    cli_plausibility("run", &s);
    cli_plausible_step("run", &s);
    if (out && cli_output_scenario("run", "-o", out, 0, &s, st.file)) return WS_EINPUT;
    if (hz * s.dt > 1 + 1e-9) return cli_failf(WS_EINPUT, "run: --rate %g Hz is above the step rate 1/run.dt = %g Hz", hz, 1 / s.dt);
    if (!play) { /* before the model build (0.5 s when the tables are not in the cache), so that a signal then also stops cleanly */
        cli_signals(on_signal); /* INT, TERM, HUP, QUIT */
    }
    ws_sim_options so = {.rigid = rigid, .cache = no_cache ? "off" : NULL};
    ws_model *m;
    /* the contact tables take about a second when they are not in the cache: say so on a terminal
       (the progress bar then writes over it) */
    const int tables_note = !quiet && !c.json && !play && isatty(2);
    if (tables_note) fprintf(stderr, "\rrun: the wheel-rail contact tables (from the cache, or built once) ...");
    if (ws_model_build(&s, &so, &m, &e)) {
        if (tables_note) fputc('\n', stderr);
        return cli_fail(&e);
    }
    sample_sink buf = {.log = {.n = 0, .rows = NULL, .axle_load = lim.axle_load}, .keep = assess};
    if (assess) {
        /* every sample the run can make: distance / speed or the duration, at the output rate */
        double T = s.duration > 0 ? s.duration : ws_model_end_distance(m) / s.speed + 1.0;
        double n = T * (hz > 0 ? hz : s.rate) + 16;
        buf.cap = n < 5e7 ? (int)n : 50000000;
        buf.log.rows = malloc((size_t)buf.cap * sizeof *buf.log.rows);
        if (!buf.log.rows) { ws_model_free(m); return cli_failf(WS_EINTERNAL, "run --assess: out of memory for %d samples", buf.cap); }
    }
    if (play) {
        ws_play_config pc;
        ws_play_config_default(&pc);
        const ws_vehicle *v = &s.vehicle;
        double l = 0.5 * v->centre_distance, wb = 0.5 * v->wheelbase;
        const double xs[4] = {l + wb, l - wb, -l + wb, -l - wb};
        for (int i = 0; i < 4; i++) pc.wheelset_x[i] = xs[i];
        pc.bogie_x[0] = l;
        pc.bogie_x[1] = -l;
        pc.pace = pace_x;
        pc.limits = lim;
        if (ws_play_open(&buf.play, &pc, &e)) { free(buf.log.rows); ws_model_free(m); return cli_fail(&e); }
    }
    ws_run_options ro = {.csv_path = out, .csv_axle_load = lim.axle_load, .rate = hz, .elements = elements,
                         .progress = !quiet && !c.json && !play && isatty(2), .on_sample = on_sample, .user = &buf,
                         .stop = &stop_signal};
    static ws_run_summary r;
    int rc = ws_run(m, &ro, &r, &e);
    if (buf.play) ws_play_close(buf.play);
    cli_signals(SIG_DFL);
    ws_model_free(m);
    if (rc != WS_OK && rc != WS_ERUN) { free(buf.log.rows); return cli_fail(&e); }
    /* the limits of the scenario's case, as everywhere else */
    ws_assess_opts ao = {.flange_angle = 70 * M_PI / 180, .mu = 0.3, .radius = lim.radius, .speed = lim.speed, .axle_load = lim.axle_load};
    static ws_assess_result ar;
    int arc = WS_OK;
    if (assess) {
        /* a failed run's samples up to its onset, as its maxima */
        if (rc == WS_ERUN && r.onset_found)
            while (buf.log.n > 0 && buf.log.rows[buf.log.n - 1].t >= r.onset_t) buf.log.n--;
        arc = ws_assess(&buf.log, &st, &ao, &ar, &e);
    }
    free(buf.log.rows);
    if (arc) return cli_fail(&e);
    if (c.json) {
        ws_json j;
        ws_json_init(&j, stdout, 1);
        ws_json_obj_begin(&j, NULL);
        run_json_body(&j, &r, &lim, !isinf(s.rail_ky));
        const cli_end end = run_end(&r);
        if (assess) cli_assess_json(&j, "assessment", &st, &ao, &ar, &end);
        ws_json_obj_end(&j);
        ws_json_finish(&j);
    } else {
        print_table(&s, &r, out, &lim, &buf);
        if (assess) {
            printf("\n");
            const cli_end end = run_end(&r);
            cli_assess_print(rc == WS_ERUN ? (r.onset_found ? "the run's samples (the run FAILED: up to its onset)" : "the run's samples (the run FAILED: up to its end)")
                             : run_finished(&r) ? "the run's samples" : "the run's samples (the run STOPPED: up to its end)",
                             &st, &ao, &ar, &end);
        }
    }
    if (rc == WS_ERUN) { /* the log ends with how it ended (csv_sink.c) */
        fprintf(stderr, "wagonsim: run failed: %s%s%s\n", r.error, out ? "; the log so far is in " : "", out ? out : "");
        return WS_ERUN;
    }
    int sig = stop_signal ? stop_signal : (r.stopped == WS_PLAY_SIGNAL ? ws_play_signal() : 0);
    if (sig) {
        fprintf(stderr, "wagonsim: run stopped by signal %d at t = %.2f s%s%s\n", sig, r.duration, out ? "; the log so far is in " : "", out ? out : "");
        return 128 + sig;
    }
    return 0;
}
