/* The multibody wagon on irregular track: what the wheels meet (issue 13). Each case writes a
 * track-geometry file of closed-form components (the measured-geometry path, so the components are
 * exactly what the test says) and runs the fully loaded C70H along a tangent at 19 m/s. */
#include <stdlib.h>
#include <unistd.h>

#include "test.h"
#include "wagonsim/analytic.h"
#include "wagonsim/contact_geom.h"
#include "wagonsim/profile.h"
#include "wagonsim/run.h"
#include "wagonsim/sim.h"

typedef double (*comp_fn)(double s);
static double zero(double s) { (void)s; return 0.0; }

/* smootherstep ramp 0 -> 1 over [a, a + len] (the wagon starts on design track) */
static double ramp(double s, double a, double len) {
    double x = (s - a) / len;
    x = x < 0 ? 0 : x > 1 ? 1 : x;
    return x * x * x * (x * (6 * x - 15) + 10);
}

#define AL_A 4e-3     /* m */
#define AL_L 120.0    /* m */
static double align_wave(double s) { return AL_A * ramp(s, 20, 40) * sin(2 * M_PI * s / AL_L); }
#define CL_C 0.030    /* m: 20 mrad over the 1.5 m base */
#define CL_L 400.0    /* m */
static double cross_wave(double s) { return CL_C * ramp(s, 20, 60) * sin(2 * M_PI * s / CL_L); }
#define GA_G 4e-3     /* m */
#define GA_L 30.0     /* m */
static double gauge_wave(double s) { return GA_G * ramp(s, 20, 20) * sin(2 * M_PI * s / GA_L); }

static void write_geometry(const char *path, double length, comp_fn v, comp_fn a, comp_fn c, comp_fn g) {
    FILE *f = fopen(path, "w");
    fprintf(f, "# closed-form test irregularity\ns[m],vertical[m],alignment[m],cross_level[m],gauge[m]\n");
    for (int i = 0; i * 0.25 <= length + 1e-9; i++) {
        double s = i * 0.25;
        fprintf(f, "%.2f,%.12e,%.12e,%.12e,%.12e\n", s, v(s), a(s), c(s), g(s));
    }
    fclose(f);
}

typedef struct rec {
    int n, cap;
    ws_sample *x;
} rec;
static int keep(void *u, const ws_sample *x) {
    rec *r = u;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 1024;
        r->x = realloc(r->x, (size_t)r->cap * sizeof *r->x);
    }
    r->x[r->n++] = *x;
    return 0;
}

/* Runs the tangent scenario over length with the geometry file (or none) and one more scenario
 * setting (or NULL), keeps every sample, and the run's failure cause (or NULL). */
static int run_geom_ex(const char *file, double length, const char *speed, const char *extra, rec *r, ws_scenario *s,
                       char *cause, size_t ncause) {
    char set_len[64], set_file[300], set_v[64];
    snprintf(set_len, sizeof set_len, "track.tangent=%gm", 0.5 * length); /* one tangent of 2 x this */
    snprintf(set_file, sizeof set_file, "track.irregularity.file=%s", file ? file : "");
    snprintf(set_v, sizeof set_v, "speed=%s", speed);
    const char *sets[6] = {set_len, "track.transition=0m", "track.curve=0m", set_v};
    int n = 4;
    if (extra) sets[n++] = extra;
    if (file) sets[n++] = set_file;
    ws_error e;
    ws_model *m = NULL;
    int rc = -1;
    if (ws_scenario_load(WS_SOURCE_DIR "/scenarios/tangent.yaml", sets, n, s, &e) || ws_model_build(s, NULL, &m, &e))
        fprintf(stderr, "%s\n", e.msg);
    else {
        ws_run_options o = {.on_sample = keep, .user = r};
        ws_run_summary sum;
        rc = ws_run(m, &o, &sum, &e);
        if (rc) fprintf(stderr, "run: %s %s\n", e.msg, sum.error);
        if (cause) snprintf(cause, ncause, "%s", sum.cause);
    }
    ws_model_free(m);
    return rc;
}
static int run_geom_at(const char *file, double length, const char *speed, rec *r, ws_scenario *s) {
    return run_geom_ex(file, length, speed, NULL, r, s, NULL, 0);
}
static int run_geom(const char *file, double length, rec *r, ws_scenario *s) { return run_geom_at(file, length, "19m/s", r, s); }

static const char *tmp_path(const char *name) {
    static char p[256];
    snprintf(p, sizeof p, "/tmp/ws_test_simirr_%d_%s", (int)getpid(), name);
    return p;
}

/* A long-wavelength alignment (4 mm, 120 m; largest curvature 1.1e-5 1/m, R = 91 km) is followed
 * kinematically: each wheelset's lateral position is the alignment at its own arc length. The
 * steady offset a curve of that radius needs, r0 e0 / (gamma R) ~ 0.42 0.75 / (0.1 91e3) = 35 um,
 * and the creepage carrying the wagon's sideways acceleration m V^2 a'' (~100 N a wheelset) are
 * small. At 12 m/s: at 15-25 m/s the loaded model hunts on S1002/UIC60 (7.3 m wavelength at
 * 19 m/s, growing to +-2 mm: docs/model.md), which a kinematic test must not ride on; at 12 m/s a
 * disturbance decays. The checks still allow a residual lateral oscillation: (1) the least-squares gain of y on the alignment
 * is 1 within 0.05 (the limit cycle is uncorrelated with the 120 m wave: its projection over the
 * ~25 cycles of the window is below (1/4)/sqrt(25)); (2) averaged over one limit-cycle wavelength
 * (19 m, which also averages the alignment: both sides alike), y is the alignment within 0.4 mm
 * (10 % of the amplitude). Measured on the irregular track's default compliant rails: gains
 * 0.9998-1.0114, averages within 0.002-0.043 mm (rigid rails: 0.9995-1.0049, 0.043-0.058 mm; rigid
 * carbody, before issue 8: 1.000-1.009, 0.04-0.13 mm). */
TEST(wheelset_follows_long_alignment) {
    const double L = 600.0;
    const char *p = tmp_path("align.csv");
    write_geometry(p, L, zero, align_wave, zero, zero);
    static ws_scenario s;
    rec r = {0};
    CHECK(run_geom_at(p, L, "12m/s", &r, &s) == WS_OK);
    CHECK(r.n > 1000);
    const double l = 0.5 * s.vehicle.centre_distance, wb = 0.5 * s.vehicle.wheelbase;
    const double xw[4] = {l + wb, l - wb, -l + wb, -l - wb};
    const double ds = r.x[2].s - r.x[1].s;
    const int w = (int)lround(19.0 / ds);
    for (int i = 0; i < 4; i++) {
        double sxy = 0, sxx = 0, worst = 0;
        for (int k = 0; k < r.n; k++) {
            if (r.x[k].s < 80) continue;
            double a = align_wave(r.x[k].s + xw[i]);
            sxy += r.x[k].y[i] * a;
            sxx += a * a;
            if (k + w < r.n) {
                double my = 0, ma = 0;
                for (int q = k; q < k + w; q++) {
                    my += r.x[q].y[i];
                    ma += align_wave(r.x[q].s + xw[i]);
                }
                worst = fmax(worst, fabs(my - ma) / w);
            }
        }
        fprintf(stderr, "wheelset %d: gain %.4f, 19 m averages within %.3f mm\n", i + 1, sxy / sxx, worst * 1e3);
        CHECK(fabs(sxy / sxx - 1) < 0.05);
        CHECK(worst < 0.1 * AL_A);
    }
    free(r.x);
    unlink(p);
}

/* A pure cross-level wave of long wavelength (30 mm over 1.5 m = 20 mrad, 400 m: 0.05 Hz at
 * 19 m/s, far below the wagon's roll modes ~1 Hz) loads the wheels as a slowly changing cant: the
 * wagon's mean unloading ratio over its four wheelsets follows the quasi-static model (Eqs. 1-14,
 * on a curve of 1e8 m: straight for the model, with the cant) at the cant under the carbody. The
 * mean, because the wave also TWISTS the track (4 mm over the 9.2 m bogie centres at its steepest)
 * and the torsionally stiff wagon answers that by diagonal load changes, +-0.05 in UN between the
 * leading and trailing wheelsets, which cancel in the mean and which Eqs. 1-14 do not have. Check:
 * the least-squares gain of the mean UN on UN_qs is 1 within 0.1 (the real suspension's carbody
 * roll on its spring nests moves its centre of gravity further to the low side than the
 * quasi-static balance has it; measured 1.059 on the default compliant rails, 1.07 on rigid ones),
 * and UN_qs itself is non-trivial (> 0.04 at 30 mm). */
TEST(cross_level_acts_as_slow_cant) {
    const double L = 800.0;
    const char *p = tmp_path("cross.csv");
    write_geometry(p, L, zero, zero, cross_wave, zero);
    static ws_scenario s;
    rec r = {0};
    CHECK(run_geom(p, L, &r, &s) == WS_OK);
    /* UN_qs at +30 mm (right-hand curve of 1e8 m: outer = left, as the tangent's UN), linear in
       the small cant */
    static ws_scenario q;
    char cant[64];
    snprintf(cant, sizeof cant, "track.cant=%.12grad", asin(CL_C / s.cant_base));
    const char *sets[] = {"track.radius=1e8m", "track.direction=right", cant};
    ws_error e;
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/tangent.yaml", sets, 3, &q, &e) == WS_OK);
    ws_qs_result qs;
    ws_qs_from_scenario(&q, &qs);
    double un_qs = 0.25 * (qs.ws[0].UN + qs.ws[1].UN + qs.ws[2].UN + qs.ws[3].UN);
    double sxy = 0, sxx = 0;
    for (int k = 0; k < r.n; k++) {
        if (r.x[k].s < 100) continue;
        double x = un_qs * cross_wave(r.x[k].s) / CL_C;
        double m = 0.25 * (r.x[k].UN[0] + r.x[k].UN[1] + r.x[k].UN[2] + r.x[k].UN[3]);
        sxy += m * x;
        sxx += x * x;
    }
    fprintf(stderr, "UN_qs at 30 mm %.4f; gain of the wagon's mean UN on UN_qs %.4f\n", un_qs, sxy / sxx);
    CHECK(fabs(un_qs) > 0.04);
    CHECK(fabs(sxy / sxx - 1) < 0.1);
    free(r.x);
    unlink(p);
}

/* A gauge-only irregularity (+-4 mm, 30 m) leaves the centred symmetric wheelsets in place: the
 * two wheels meet mirror-image rails, so no lateral force arises and y stays 0; what changes is the
 * contact geometry: the contact points move with the rails (the wheel's contact on a wider gauge
 * lies further out on the tread), by a good part of g/2, the same on both sides. The model is
 * mirror-symmetric to rounding only, and its unstable lateral mode (the limit cycle above) grows a
 * rounding asymmetry: measured |y| 1.5e-14 m with the rigid carbody, 1e-8 m (the same in Release
 * and Debug+ASan) since the carbody twists (issue 8), and 6.7 um of contact-point asymmetry (the
 * S1002/UIC60 contact jump at y ~ 0 magnifies y). Tolerances: |y| < 10 um (1/400 of the gauge wave), contact asymmetry < 0.1 mm (1 %
 * of the 14 mm shift), |UN| < 1e-3. The run gives rigid rails explicitly (irregular track's default
 * is compliant): compliant rails balance each wheel's rail to a tolerance, not to rounding, and
 * their 300 N, carried on by the rail's damper, is ~9 um of jitter between the two rails, which at
 * S1002/UIC60's contact jump gives |UN| 0.095 here (docs/track.md, "Lateral rail compliance"). */
TEST(gauge_only_changes_contact_geometry) {
    const double L = 300.0;
    const char *p = tmp_path("gauge.csv");
    write_geometry(p, L, zero, zero, zero, gauge_wave);
    static ws_scenario s;
    rec r = {0}, r0 = {0};
    CHECK(run_geom_ex(p, L, "19m/s", "track.rail_ky=inf", &r, &s, NULL, 0) == WS_OK);
    CHECK(run_geom(NULL, L, &r0, &s) == WS_OK);
    double ymax = 0, dyc = 0, asym = 0, dP = 0;
    for (int k = 0; k < r.n && k < r0.n; k++) {
        if (r.x[k].s < 60) continue;
        for (int i = 0; i < 4; i++) {
            ymax = fmax(ymax, fabs(r.x[k].y[i]));
            double dl = r.x[k].yc[i][0] - r0.x[k].yc[i][0], dr = r.x[k].yc[i][1] - r0.x[k].yc[i][1];
            dyc = fmax(dyc, fabs(dl));
            asym = fmax(asym, fabs(dl + dr)); /* mirror image: the right moves by -dl */
            dP = fmax(dP, fabs(r.x[k].P[i][0] - r.x[k].P[i][1]) / (r.x[k].P[i][0] + r.x[k].P[i][1]));
        }
    }
    fprintf(stderr, "largest |y| %.3g um, contact shift %.3f mm (g/2 = %.1f mm), asymmetry %.3g um, |UN| %.2g\n", ymax * 1e6, dyc * 1e3, GA_G * 500, asym * 1e6, dP);
    CHECK(ymax < 1e-5);
    CHECK(dyc > 0.25 * GA_G / 2);
    CHECK(asym < 1e-4);
    CHECK(dP < 1e-3);
    free(r.x);
    free(r0.x);
    unlink(p);
}

/* A gauge pinch: the gauge narrows by PI_G = 16 mm (20 m ramps either side of a 20 m plateau, so
 * that every wheelset of the wagon stands in the plateau while its centre is within 4 m of the
 * plateau's middle), more than the S1002 wheelset's free play on UIC60. A centred wheelset then
 * meets each rail PI_G/2 = 8 mm further in than on design gauge: both flanges touch, and the rails,
 * lateral springs of stiffness k (track.rail_ky = 32 MN/m), spread. A wheel on its flange lies at
 * most u70 outward of its rail, the shift at which the level wheel's contact reaches 70 deg (the
 * flank; ws_geom_rigid, level; a wheelset lifted between its flanges, as a wedge, meets the flank
 * further in), so the two rails together have yielded at least PI_G - 2 u70: over the plateau a
 * wheelset's mean Q_L + Q_R >= k (PI_G - 2 u70) (5 % for the creep forces' share), and each Q below
 * k PI_G/2. On the flanges: contact angle > 45 deg in 90 % of the samples (the wheel's load flickers
 * between its gauge corner, 36 deg, and its flange from step to step: docs/track.md). On rigid rails
 * (the default, track.rail_ky = inf) the same run fails as a gauge pinch. 12 m/s: the loaded
 * wagon's lateral mode is stable there (docs/model.md). */
#define PI_G 0.016
#define PI_K "32MN/m" /* docs/track.md: the rail under a wheel on ballasted track, 60 kg/m rail */
static double pinch(double s) { return -PI_G * (ramp(s, 100, 20) - ramp(s, 140, 20)); }

TEST(gauge_pinch_spreads_compliant_rails) {
    const double L = 300.0;
    const char *p = tmp_path("pinch.csv");
    write_geometry(p, L, zero, zero, zero, pinch);
    static ws_scenario s;
    rec r = {0}, rr = {0};
    char cause[64] = "";
    CHECK(run_geom_ex(p, L, "12m/s", "track.rail_ky=" PI_K, &r, &s, cause, sizeof cause) == WS_OK);
    CHECK(run_geom_ex(p, L, "12m/s", "track.rail_ky=inf", &rr, &s, cause, sizeof cause) == WS_ERUN); /* rigid rails */
    CHECK(strcmp(cause, "gauge pinch") == 0);
    static ws_scenario c;
    const char *kset[] = {"track.rail_ky=" PI_K};
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/tangent.yaml", kset, 1, &c, NULL) == WS_OK);
    const double k = c.rail_ky;
    CHECK(isfinite(k) && k > 0);
    /* the level wheel's contact angle over its outward shift, in 10 um steps */
    ws_profile *wp = NULL, *rp = NULL;
    ws_geom *g = NULL;
    ws_geom_def d = ws_geom_default();
    d.gauge = c.gauge;
    d.inclination = c.inclination;
    d.back_to_back = c.vehicle.back_to_back;
    d.r0 = c.vehicle.wheel_radius;
    d.level = 1;
    ws_error e;
    CHECK(ws_profile_load(c.vehicle.wheel_profile, WS_PROFILE_WHEEL, &wp, &e) == WS_OK);
    CHECK(ws_profile_load(c.rail_profile, WS_PROFILE_RAIL, &rp, &e) == WS_OK);
    CHECK(ws_geom_create(wp, rp, &d, &g, &e) == WS_OK);
    double u70 = NAN;
    for (int q = 0; q < 1200 && g && isnan(u70); q++) {
        ws_rigid rg;
        if (ws_geom_rigid(g, q * 1e-5, &rg, &e) == WS_OK && fabs(rg.s[0].c.delta) >= 70 * M_PI / 180) u70 = q * 1e-5;
    }
    CHECK(u70 > 0);
    double qmax = 0, sum[4] = {0}, worst = INFINITY, spread[4] = {0}, narrow = INFINITY, dkq = 0;
    int n = 0, nflange = 0;
    for (int j = 0; j < r.n; j++) {
        if (fabs(r.x[j].s - 130) > 4) continue;
        n++;
        for (int i = 0; i < 4; i++)
            for (int side = 0; side < 2; side++) {
                qmax = fmax(qmax, r.x[j].Q[i][side]);
                sum[i] += r.x[j].Q[i][side];
                spread[i] += r.x[j].ry[i][side];
                nflange += r.x[j].delta[i][side] > M_PI / 4;
                dkq = fmax(dkq, fabs(k * r.x[j].ry[i][side] - r.x[j].Q[i][side]));
            }
    }
    for (int i = 0; i < 4; i++) narrow = fmin(narrow, spread[i] / (n > 0 ? n : 1));
    /* the logged yields: each wheelset's rails spread apart by what its flanges need, PI_G - 2 u70
       (its mean over the window, 5 %: the flanges ride a little below 70 deg), and each rail stands
       where its spring carries its wheel's push, k ry = Q, to 10 % of the largest Q (the creep
       forces' push enters the rail's balance from the step before, the damper adds c dry/dt:
       measured 4.3 % at the irregular track's 1 ms) */
    fprintf(stderr, "rails: the least spread wheelset's mean ry_L + ry_R %.2f mm against PI_G - 2 u70 = %.2f mm; largest |k ry - Q| %.2f kN\n",
            narrow * 1e3, (PI_G - 2 * u70) * 1e3, dkq / 1e3);
    CHECK(narrow >= 0.95 * (PI_G - 2 * u70));
    CHECK(dkq <= 0.1 * qmax);
    for (int j = 0; j < rr.n; j++) /* rigid rails do not yield */
        for (int i = 0; i < 4; i++) CHECK(rr.x[j].ry[i][0] == 0 && rr.x[j].ry[i][1] == 0);
    const double want = k * (PI_G - 2 * u70);
    for (int i = 0; i < 4; i++) worst = fmin(worst, sum[i] / (n > 0 ? n : 1));
    fprintf(stderr, "pinch %.0f mm: the smallest wheelset's mean Q_L + Q_R %.1f kN against k (PI_G - 2 u70) = %.1f kN "
            "(u70 %.2f mm, k %.0f MN/m); largest Q %.1f kN; on the flanges in %.1f %% of %d samples; rigid rails: %s\n",
            PI_G * 1e3, worst / 1e3, want / 1e3, u70 * 1e3, k / 1e6, qmax / 1e3, 100.0 * nflange / (8.0 * n), n, cause);
    CHECK(n > 50);
    CHECK(worst >= 0.95 * want);
    CHECK(qmax < k * PI_G / 2);
    CHECK(nflange >= 0.9 * 8 * n);
    ws_geom_free(g);
    ws_profile_free(wp);
    ws_profile_free(rp);
    free(r.x);
    free(rr.x);
    unlink(p);
}

/* The shipped example (scenarios/measured.yaml: German low-disturbance track, 2 mm rms vertical,
 * 0.3 mm rms gauge; synthetic, not a measurement) with the wagon flanging in the 350 m curve: with
 * gauge deviations the two wheels' shifts are no mirror images and the wheelset's roll leaves a
 * wheel's table band near the flange's contact jump; taken at the band's edge without the excess
 * as a height, the gaps were off by ~1 mm and the wheelset climbed off (Q/P 0.51, a wheel lifted,
 * y 28 mm at s = 410 m). On good track the loaded wagon at 19 m/s must stay well inside the
 * unloading limit 0.6 (GB/T 5599 allows 0.65) and a Q/P of 0.8 (docs/safety-limits). */
TEST(measured_example_stays_on_the_rails) {
    static ws_scenario s;
    ws_error e;
    ws_model *m = NULL;
    CHECK(ws_scenario_load(WS_SOURCE_DIR "/scenarios/measured.yaml", NULL, 0, &s, &e) == WS_OK);
    CHECK(ws_model_build(&s, NULL, &m, &e) == WS_OK);
    if (!m) return;
    ws_run_options o = {0};
    ws_run_summary sum;
    CHECK(ws_run(m, &o, &sum, &e) == WS_OK && sum.complete);
    fprintf(stderr, "max Q/P %.3f, max dP/P %.3f\n", sum.max.QP.value, sum.max.dPP.value);
    CHECK(sum.max.dPP.value < 0.6);
    CHECK(sum.max.QP.value < 0.8);
    ws_model_free(m);
}
