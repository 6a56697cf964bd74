/* wagonsim advise: the safe region of cargo gravity-centre offsets over a speed range
 * (include/wagonsim/advise.h), as a table and a gnuplot plot, against the Chinese loading rules. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "wagonsim/advise.h"
#include "wagonsim/assess.h"
#include "wagonsim/analytic.h"
#include "wagonsim/limits.h"
#include "wagonsim/outfile.h"
#include "wagonsim/scenario.h"
#include "wagonsim/spectrum.h"

#define CR_LATERAL 0.100 /* m: the loading rules' largest lateral offset of the cargo gravity centre */

/* The speeds text with the user's unit on every number: "40:90km/h" means 40 to 90 km/h (a bare
 * number alone stays m/s, as everywhere), and that unit ("" for none) for the default step and the
 * output. */
static void speed_unit(const char *in, char *out, size_t n, char *unit, size_t un) {
    unit[0] = 0;
    for (const char *p = in; *p;) { /* the last unit written */
        size_t l = strcspn(p, ":,");
        char *e;
        strtod(p, &e);
        if (e > p && e < p + l) snprintf(unit, un, "%.*s", (int)(p + l - e), e);
        p += l;
        if (*p) p++;
    }
    size_t o = 0;
    for (const char *p = in; *p && o < n;) {
        size_t l = strcspn(p, ":,");
        char *e;
        strtod(p, &e);
        o += (size_t)snprintf(out + o, n - o, "%.*s%s", (int)l, p, e == p + l ? unit : "");
        p += l;
        if (*p && o < n) out[o++] = *p++;
    }
    if (o < n) out[o] = 0;
}

/* A speed in the user's unit: km/h when they wrote km/h, else m/s. */
static double in_unit(double v, int kmh) { return kmh ? v * 3.6 : v; }

/* The limit that bounds a ray, e.g. "dP/P 0.65" or "H 76.7 kN"; "run failed" for a failed run. */
static void limit_text(const ws_advise_ray *y, char *b, size_t n) {
    if (isnan(y->worst_limit)) snprintf(b, n, "%s", strcmp(y->worst, "failed") == 0 ? "run failed" : y->worst);
    else if (strcmp(y->worst, "H") == 0) snprintf(b, n, "H %.1f kN", y->worst_limit / 1e3);
    else snprintf(b, n, "%s %.2f", y->worst, y->worst_limit);
}

static void bound_text(const ws_advise_ray *y, int kmh, char *b, size_t n) {
    char l[48];
    limit_text(y, l, sizeof l);
    const char *u = kmh ? "km/h" : "m/s";
    if (isnan(y->bound)) snprintf(b, n, "none (%s at %.4g %s)", l, in_unit(y->worst_speed, kmh), u);
    else if (y->by_body) snprintf(b, n, "%+.0f mm (body)", y->bound * 1e3);
    else snprintf(b, n, "%+.0f mm (%s at %.4g %s)", y->bound * 1e3, l, in_unit(y->worst_speed, kmh), u);
    size_t o = strlen(b);
    if (!isnan(y->worst_seed) && o > 0 && o + 1 < n) snprintf(b + o - 1, n - o + 1, ", seed %.0f)", y->worst_seed);
}

/* Progress on a terminal: bounds done, evaluations, elapsed time. */
typedef struct progress_ctx { double t0, last; int shown; } progress_ctx;
static double wall(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
static void progress(int done, int nrays, long evals, void *ctx) {
    progress_ctx *p = ctx;
    double t = wall();
    if (done < nrays && t - p->last < 0.2) return; /* at most 5 redraws a second, and the last */
    p->last = t;
    fprintf(stderr, "\radvise: %d/%d bounds found, %ld evaluations, %.1f s", done, nrays, evals, t - p->t0);
    p->shown = 1;
}

int cmd_advise(int argc, char **argv) {
    const char *vopt = NULL, *ropt = NULL, *zopt = "1.6:2.4:0.4", *jopt = "1", *tolopt = NULL, *out = NULL, *stdname = "gb5599", *seedopt = NULL;
    int analytic = 0, rigid = 0, noplot = 0;
    const cli_opt opts[] = {
        {"--speed", "FROM:TO[:STEP]|LIST", "speeds that must all be safe (required; FROM:TO steps by 5 in the unit given: 40:90km/h by 5 km/h)", &vopt, NULL},
        {"--radius", "LIST|FROM:TO:STEP", "curve radii that must all be safe (default: the scenario's)", &ropt, NULL},
        {"--z", "LIST|FROM:TO:STEP", "cargo gravity-centre heights above rail (default 1.6:2.4:0.4 m)", &zopt, NULL},
        {"-j", "N", "threads (rays in parallel; default 1)", &jopt, NULL},
        {"--analytic", NULL, "the quasi-static model (fast first answer) instead of the multibody run", NULL, &analytic},
        {"--rigid", NULL, "multibody run with the paper's assumptions (rigid suspension)", NULL, &rigid},
        {"--seeds", "N", "multibody run: every condition on N seeds of the irregularity (track.irregularity.seed .. + N-1), the worst counted", &seedopt, NULL},
        {"--tol", "LENGTH", "bisection tolerance on the boundary (default 1 mm analytic, 10 mm simulated)", &tolopt, NULL},
        {"-o", "DIR", "write DIR/advise.csv, DIR/advise.gp and (with gnuplot) DIR/advise.png", &out, NULL},
        {"--no-plot", NULL, "with -o: do not run gnuplot", NULL, &noplot},
        CLI_STANDARD_OPT(stdname),
    };
    const int nopts = (int)(sizeof opts / sizeof opts[0]);
    cli_common c;
    if (cli_parse("advise", argc, argv, opts, nopts, 1, 0, &c)) return WS_EINPUT;
    if (c.help) {
        cli_print_help("advise", "SCENARIO --speed 10:25 [--radius R,...] [--z LIST] [-j N] [--analytic | --seeds N] [-o DIR]",
                       "The region of cargo gravity-centre offsets for which every index stays within its limit\n"
                       "at every speed (and radius): for each height z, the lateral offsets y (+ left) by bisection\n"
                       "from y = 0 towards each side; at the scenario's z, the longitudinal offsets x. Limits: the\n"
                       "standard's (--standard) for each speed and radius: dP/P (|UN| for --analytic), Q/P and H\n"
                       "(the simulator's largest sampled values, unfiltered). Compared with the Chinese loading\n"
                       "rules: lateral offset <= 100 mm, bogie load difference <= 10 t.\n"
                       "--seeds N (a scenario with track.irregularity.spectrum): each condition runs on the\n"
                       "seeds seed, seed+1, .., seed+N-1 and is safe only when every seed's run is; the bound\n"
                       "names the seed that exceeded. Default: the scenario as it is (design track unless it\n"
                       "has an irregularity).",
                       opts, nopts, 1, 0);
        return 0;
    }
    if (c.npos != 1) return cli_failf(WS_EINPUT, "advise: expected one scenario file (see wagonsim advise --help)");
    if (!vopt) return cli_failf(WS_EINPUT, "advise: --speed FROM:TO is required");
    if (analytic && rigid) return cli_failf(WS_EINPUT, "advise: --rigid is for the multibody run, not --analytic");
    char vbuf[300], vtxt[256], vunit[32];
    speed_unit(vopt, vtxt, sizeof vtxt, vunit, sizeof vunit);
    const int kmh = strcmp(vunit, "km/h") == 0;
    if (strchr(vopt, ':') && !strchr(strchr(vopt, ':') + 1, ':')) snprintf(vbuf, sizeof vbuf, "%s:5%s", vtxt, vunit);
    else snprintf(vbuf, sizeof vbuf, "%s", vtxt);
    static double vs[WS_ADVISE_MAX_COND], rs[WS_ADVISE_MAX_COND], zs[WS_ADVISE_MAX_Z];
    int nv = 0, nr = 0, nz = 0;
    if (cli_range("advise", "--speed", vbuf, WS_DIM_VELOCITY, vs, WS_ADVISE_MAX_COND, &nv)) return WS_EINPUT;
    if (strchr(vopt, ':') && !strchr(strchr(vopt, ':') + 1, ':') && nv >= 1) {
        /* FROM:TO with the default step: make sure TO itself is among the speeds */
        double to;
        if (cli_quantity("advise", "--speed", strchr(vtxt, ':') + 1, WS_DIM_VELOCITY, &to)) return WS_EINPUT;
        if (vs[nv - 1] < to - 1e-9 && nv < WS_ADVISE_MAX_COND) vs[nv++] = to;
    }
    if (ropt && cli_range("advise", "--radius", ropt, WS_DIM_LENGTH, rs, WS_ADVISE_MAX_COND, &nr)) return WS_EINPUT;
    if (cli_range("advise", "--z", zopt, WS_DIM_LENGTH, zs, WS_ADVISE_MAX_Z, &nz)) return WS_EINPUT;
    long nj, nseeds = 0;
    if (cli_int("advise", "-j", jopt, 1, 64, &nj)) return WS_EINPUT;
    if (seedopt && cli_int("advise", "--seeds", seedopt, 1, 1000, &nseeds)) return WS_EINPUT;
    if (seedopt && analytic) return cli_failf(WS_EINPUT, "advise: --seeds is for the multibody run: the quasi-static model (--analytic) is of design track");
    double tol = analytic ? 1e-3 : 1e-2;
    /* the boundary lies within half the body's width (about 1.5 m): a tolerance up to 0.1 m */
    if (cli_quantity_in("advise", "--tol", tolopt, WS_DIM_LENGTH, 0, 0.1, CLI_GT, &tol)) return WS_EINPUT;
    static ws_scenario s;
    static ws_standard st;
    ws_error e;
    if (ws_scenario_load(c.pos[0], c.sets, c.nsets, &s, &e)) return cli_fail(&e);
    if (ws_qs_curve_supported(&s, "advise", &e)) return cli_fail(&e); /* no cargo to place */
    if (nseeds > 1 && (s.irr_file[0] || s.irr_spectrum == WS_SPEC_NONE))
        return cli_failf(WS_EINPUT, "advise: --seeds %ld: %s has %s; seeds need track.irregularity.spectrum (e.g. --set track.irregularity.spectrum=fra-5)",
                         nseeds, c.pos[0], s.irr_file[0] ? "a measured irregularity file" : "no track irregularity");
    if (cli_values_as_key("advise", "--speed", &s, "speed", vs, nv) || cli_values_as_key("advise", "--radius", &s, "track.radius", rs, nr) ||
        cli_values_as_key("advise", "--z", &s, "load.cg.z", zs, nz))
        return WS_EINPUT;
    if (ws_standard_load(stdname, &st, &e)) return cli_fail(&e);
    cli_plausibility("advise", &s);
    cli_plausible_step("advise", &s);
    for (int i = 0; i < nv; i++) cli_plausible_speed("advise", &s, vs[i]);
    /* the limits at each condition, for the header (ws_advise takes them per condition the same way) */
    ws_case_limits lims[WS_ADVISE_MAX_COND];
    int nl = 0;
    for (int ir = 0; ir < (nr ? nr : 1); ir++)
        for (int iv = 0; iv < nv; iv++) {
            static ws_scenario t;
            t = s;
            t.speed = vs[iv];
            if (nr) t.radius = rs[ir];
            ws_scenario_case_limits(&st, &t, &lims[nl++]);
        }
    if (analytic) {
        int any = 0;
        for (int i = 0; i < nl; i++) any |= !isnan(lims[i].value[WS_LIM_DPP]);
        if (!any)
            return cli_failf(WS_EINPUT, "advise: --analytic assesses dP/P (|UN|) only, and %s gives no dP/P limit here: use the multibody run", st.name);
    }
    if (out && cli_output_scenario("advise", "-o", out, 1, &s, st.file)) return WS_EINPUT;
    ws_advise_opts o = {.nspeeds = nv, .speeds = vs, .nradii = nr, .radii = rs, .nz = nz, .z = zs, .tol = tol,
                        .analytic = analytic, .rigid = rigid, .seeds = (int)nseeds, .threads = (int)nj, .standard = &st};
    progress_ctx pc = {wall(), 0, 0};
    if (isatty(2)) o.progress = progress, o.progress_ctx = &pc;
    static ws_advise_result r;
    int arc = ws_advise(&s, &o, &r, &e);
    if (pc.shown) fputc('\n', stderr);
    if (arc) return cli_fail(&e);

    printf("safe loading for %s (%s), %s, cargo %.1f t\n", s.file, s.vehicle.name,
           analytic ? "quasi-static model" : rigid ? "multibody run (rigid)" : "multibody run", s.load_mass / 1e3);
    printf("  every speed of");
    for (int i = 0; i < nv; i++) printf(" %.4g", in_unit(vs[i], kmh));
    printf(" %s (", kmh ? "km/h" : "m/s");
    for (int i = 0; i < nv; i++) printf("%s%.4g", i ? " " : "", kmh ? vs[i] : vs[i] * 3.6);
    printf(" %s)", kmh ? "m/s" : "km/h");
    if (nr) { printf(" at R ="); for (int i = 0; i < nr; i++) printf(" %g", rs[i]); printf(" m"); }
    else printf(" at R = %g m", s.radius);
    printf(", cant %.1f mm (%.3f deg)\n", s.cant_base * sin(s.cant) * 1e3, s.cant * 180 / M_PI);
    if (s.irr_spectrum != WS_SPEC_NONE && !s.irr_file[0] && s.irr_scale > 0) {
        if (nseeds > 1)
            printf("  track irregularity %s x%g, %g..%g m: the worst of %ld seeds (%.0f..%.0f) at every condition\n", ws_spectrum_name(s.irr_spectrum),
                   s.irr_scale, s.irr_lmin, s.irr_lmax, nseeds, s.irr_seed, s.irr_seed + (double)nseeds - 1);
        else
            printf("  track irregularity %s x%g, %g..%g m: one seed (%.0f); --seeds N takes the worst of N\n", ws_spectrum_name(s.irr_spectrum),
                   s.irr_scale, s.irr_lmin, s.irr_lmax, s.irr_seed);
    } else if (s.irr_file[0] && s.irr_scale > 0) {
        printf("  track irregularity read from %s x%g\n", s.irr_file, s.irr_scale);
    }
    printf("  limits of %s (%s), static axle load P0 = %.1f kN:", st.name, st.id, lims[0].axle_load / 1e3);
    /* each index's limits over the conditions: one value, or its range */
    static const char *const IDX[WS_LIM_N] = {"Q/P", "dP/P", "H"};
    for (int k = 0; k < WS_LIM_N; k++) {
        if (analytic && k != WS_LIM_DPP) continue;
        double lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < nl; i++) lo = fmin(lo, lims[i].value[k]), hi = fmax(hi, lims[i].value[k]);
        double sc = k == WS_LIM_H ? 1e-3 : 1;
        const char *u = k == WS_LIM_H ? " kN" : "";
        if (!isfinite(lo)) printf(" %s none;", IDX[k]);
        else if (lo == hi && k == WS_LIM_H) printf(" %s %.1f%s (%s);", IDX[k], lo * sc, u, lims[0].text[k]);
        else if (lo == hi) printf(" %s %.2f;", IDX[k], lo);
        else printf(" %s %.*f..%.*f%s;", IDX[k], k == WS_LIM_H ? 1 : 2, lo * sc, k == WS_LIM_H ? 1 : 2, hi * sc, u);
    }
    printf("%s boundary to %.0f mm; %ld evaluations\n", analytic ? " (|UN| for dP/P);" : "", tol * 1e3, r.runs);
    /* the sides by name: left/right and, in a curve, outer/inner */
    const int curve = nr > 0 || !isinf(s.radius);
    char hr[48], hl[48];
    snprintf(hr, sizeof hr, "y towards the right%s", !curve ? "" : cli_outer_is_left(&s) ? " (inner rail)" : " (outer rail)");
    snprintf(hl, sizeof hl, "y towards the left%s", !curve ? "" : cli_outer_is_left(&s) ? " (outer rail)" : " (inner rail)");
    printf("  lateral offset y of the cargo gravity centre (+ left), per height:\n");
    printf("  %8s  %-33s %-33s %s\n", "z [m]", hr, hl, "CR rule |y| <= 100 mm");
    for (int k = 0; k < nz; k++) {
        const ws_advise_ray *a = &r.ray[2 * k], *b = &r.ray[2 * k + 1];
        char ta[64], tb[64];
        bound_text(a, kmh, ta, sizeof ta);
        bound_text(b, kmh, tb, sizeof tb);
        const char *cr;
        if (isnan(a->bound) || isnan(b->bound)) cr = "no safe offset: the rule is not enough";
        else if (a->bound <= -CR_LATERAL && b->bound >= CR_LATERAL) cr = "safe over all of it";
        else cr = "NOT safe over all of it";
        printf("  %8.3f  %-33s %-33s %s\n", a->z, ta, tb, cr);
    }
    const ws_advise_ray *xn = &r.ray[2 * nz], *xp = &r.ray[2 * nz + 1];
    char tn[64], tp[64];
    bound_text(xn, kmh, tn, sizeof tn);
    bound_text(xp, kmh, tp, sizeof tp);
    printf("  longitudinal offset x (+ towards bogie 1) at z = %.3f m, y = 0: %s .. %s\n", xn->z, tn, tp);
    printf("  CR rule bogie load difference <= 10 t: |x| <= 10 t l / m_load = %.0f mm (l = %.2f m): %s\n", r.x_cr * 1e3, r.l,
           (!isnan(xn->bound) && !isnan(xp->bound) && xn->bound <= -r.x_cr && xp->bound >= r.x_cr) ? "the indices allow all of it"
                                                                                              : "the indices are stricter");
    if (out) {
        if (ws_mkdir_p(out, &e)) return cli_fail(&e);
        char path[4096];
        snprintf(path, sizeof path, "%s/advise.csv", out);
        ws_outfile f;
        if (ws_outfile_open(&f, path, &e)) return cli_fail(&e);
        fprintf(f.fp, "axis,z_m,dir,bound_m,by_body,limited_by,limit,at_speed_mps,evals%s\n", nseeds > 1 ? ",seeds,at_seed" : "");
        for (int i = 0; i < r.nrays; i++) {
            const ws_advise_ray *y = &r.ray[i];
            fprintf(f.fp, "%c,%.6g,%+d,%.6g,%d,%s,%.9g,%g,%d", y->axis, y->z, y->dir, y->bound, y->by_body, y->worst, y->worst_limit,
                    y->worst_speed, y->evals);
            if (nseeds > 1) fprintf(f.fp, ",%ld,%.17g", nseeds, y->worst_seed);
            fputc('\n', f.fp);
        }
        if (ws_outfile_commit(&f, &e)) return cli_fail(&e);
        /* the region's outline in (y, z): right bounds upwards, left bounds downwards */
        snprintf(path, sizeof path, "%s/region.csv", out);
        if (ws_outfile_open(&f, path, &e)) return cli_fail(&e);
        fprintf(f.fp, "y_m,z_m\n");
        int first = -1;
        for (int k = 0; k < nz; k++)
            if (!isnan(r.ray[2 * k].bound)) { fprintf(f.fp, "%.6g,%.6g\n", r.ray[2 * k].bound, zs[k]); if (first < 0) first = k; }
        for (int k = nz - 1; k >= 0; k--)
            if (!isnan(r.ray[2 * k + 1].bound)) fprintf(f.fp, "%.6g,%.6g\n", r.ray[2 * k + 1].bound, zs[k]);
        if (first >= 0) fprintf(f.fp, "%.6g,%.6g\n", r.ray[2 * first].bound, zs[first]);
        if (ws_outfile_commit(&f, &e)) return cli_fail(&e);
        snprintf(path, sizeof path, "%s/advise.gp", out);
        if (ws_outfile_open(&f, path, &e)) return cli_fail(&e);
        fprintf(f.fp, "# written by wagonsim advise; edit to restyle, rerun with: gnuplot advise.gp\n");
        fprintf(f.fp, "set terminal pngcairo size 900,600 font ',10'\nset output 'advise.png'\nset termoption noenhanced\n");
        fprintf(f.fp, "set datafile separator ','\nset datafile columnheaders\n");
        char Rt[128];
        if (nr) {
            size_t o2 = (size_t)snprintf(Rt, sizeof Rt, "R =");
            for (int i = 0; i < nr && o2 < sizeof Rt; i++) o2 += (size_t)snprintf(Rt + o2, sizeof Rt - o2, "%s %g", i ? "," : "", rs[i]);
            if (o2 < sizeof Rt) snprintf(Rt + o2, sizeof Rt - o2, " m");
        } else if (isinf(s.radius)) snprintf(Rt, sizeof Rt, "tangent track");
        else snprintf(Rt, sizeof Rt, "R = %g m", s.radius);
        fprintf(f.fp, "set title \"Safe cargo gravity-centre offsets (%s)\\n%s, cant %.0f mm, v = %.4g..%.4g %s, cargo %.1f t\\n"
                      "every index within the limits of %s at every speed\"\n",
                analytic ? "quasi-static model" : rigid ? "multibody run, rigid" : "multibody run", Rt, s.cant_base * sin(s.cant) * 1e3,
                in_unit(vs[0], kmh), in_unit(vs[nv - 1], kmh), kmh ? "km/h" : "m/s", s.load_mass / 1e3, st.name);
        /* one unit per axis: y in mm, z in m; the legend right of the plot, clear of the x label */
        fprintf(f.fp, "set xlabel 'cargo gravity centre y [mm] (+ left%s)'\nset ylabel 'cargo gravity centre height z [m] above rail'\n",
                !curve ? "" : cli_outer_is_left(&s) ? ", towards the outer rail" : ", towards the inner rail");
        fprintf(f.fp, "set grid\nset key outside right top vertical\nset rmargin at screen 0.74\nset offsets graph 0.06, graph 0.06, graph 0.06, 0\n");
        fprintf(f.fp, "set arrow from %g, graph 0 to %g, graph 1 nohead dt 2 lc 'red'\n", -CR_LATERAL * 1e3, -CR_LATERAL * 1e3);
        fprintf(f.fp, "set arrow from %g, graph 0 to %g, graph 1 nohead dt 2 lc 'red'\n", CR_LATERAL * 1e3, CR_LATERAL * 1e3);
        /* what bounds each side: the index, its limit and the speed, beside the bound */
        for (int k = 0; k < nz; k++)
            for (int d = 0; d < 2; d++) {
                const ws_advise_ray *y = &r.ray[2 * k + d];
                if (isnan(y->bound) || y->by_body) continue;
                char l[48];
                limit_text(y, l, sizeof l);
                fprintf(f.fp, "set label '%s at %.4g %s' at %.6g, %.6g %s offset %d,0.8 font ',8'\n", l, in_unit(y->worst_speed, kmh),
                        kmh ? "km/h" : "m/s", y->bound * 1e3, zs[k], d ? "right" : "left", d ? -1 : 1);
            }
        if (nz == 1) {
            /* one height: the safe span as a bar (not a line on a 1.98 .. 2.02 m axis) */
            double lo = r.ray[0].bound, hi = r.ray[1].bound;
            fprintf(f.fp, "set yrange [%.6g:%.6g]\nset ytics (%.6g)\nset style fill transparent solid 0.3\n", zs[0] - 0.3, zs[0] + 0.3, zs[0]);
            if (!isnan(lo) && !isnan(hi))
                fprintf(f.fp, "plot '+' using (%.6g):(%.6g):(%.6g):(%.6g):(%.6g):(%.6g) every ::0::0 with boxxyerror lc 'forest-green' title 'safe span', \\\n"
                              "     NaN with lines dt 2 lc 'red' title 'CR rule |y| <= 100 mm'\n",
                        0.5e3 * (lo + hi), zs[0], lo * 1e3, hi * 1e3, zs[0] - 0.1, zs[0] + 0.1);
            else
                fprintf(f.fp, "set label 'no safe offset at this height' at graph 0.5, graph 0.5 center\n"
                              "plot NaN with lines dt 2 lc 'red' title 'CR rule |y| <= 100 mm'\n");
        } else {
            fprintf(f.fp, "plot 'region.csv' using ($1*1000):2 with filledcurves closed fs transparent solid 0.3 lc 'forest-green' title 'safe region', \\\n"
                          "     '' using ($1*1000):2 with linespoints lc 'forest-green' pt 7 title 'boundary (bisection)', \\\n"
                          "     NaN with lines dt 2 lc 'red' title 'CR rule |y| <= 100 mm'\n");
        }
        if (ws_outfile_commit(&f, &e)) return cli_fail(&e);
        printf("  files: %s/advise.csv, %s/region.csv, %s/advise.gp", out, out, out);
        if (!noplot) {
            int g = ws_run_gnuplot(out, "advise.gp");
            if (g == 0) printf(", %s/advise.png\n", out);
            else if (g == 1) printf("\n  (gnuplot not installed: run 'gnuplot advise.gp' in %s)\n", out);
            else { printf("\n"); return cli_failf(WS_EINTERNAL, "advise: gnuplot failed on %s/advise.gp (its messages: %s/advise.gp.log)", out, out); }
        } else printf("\n");
    }
    return 0;
}
