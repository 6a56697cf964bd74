/* Wheelset contact (wheelset_contact.h): closed forms on a cone/knife, mirror symmetry, Hertz,
 * linear creep, saturation, table interpolation error against ws_geom_wheel. */
#include "test.h"
#include "wagonsim/creep.h"
#include "wagonsim/hertz.h"
#include "wagonsim/wheelset_contact.h"

static ws_wsc_model *make(const char *wheel, const char *rail, double ymax, int law, ws_profile **w, ws_profile **r) {
    ws_error e;
    if (ws_profile_load(wheel, WS_PROFILE_WHEEL, w, &e) || ws_profile_load(rail, WS_PROFILE_RAIL, r, &e)) return NULL;
    ws_geom_def d = ws_geom_default();
    d.r0 = 0.46;
    ws_wsc_params p = ws_wsc_default();
    p.ymax = ymax;
    p.creep = law;
    ws_wsc_model *m = NULL;
    if (ws_wsc_create(*w, *r, &d, &p, &m, &e)) fprintf(stderr, "%s\n", e.msg);
    return m;
}

static void done(ws_wsc_model *m, ws_profile *w, ws_profile *r) {
    ws_wsc_free(m);
    ws_profile_free(w);
    ws_profile_free(r);
}

/* Cone (tan gamma = 0.05) on knife-edge rails: the contact is where the wheel passes over the edge,
 * so r = r0 + gamma sig y exactly, dr = 2 gamma y, delta = atan(gamma); the table is linear in y, so
 * interpolation is exact to rounding (tolerance 1e-12 m / 1e-12 rad). Creepages at spin = vx/r0:
 * xi = (r0 - r)/r0 (1e-12), pure yaw eta = -psi/cos(delta) (second order in psi: 1e-4 relative at
 * 5 mrad), spin phi = -sig sin(delta)/r0 (1e-12). */
TEST(cone_knife_closed_forms) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("cone:0.05", "knife", 0.005, WS_CREEP_LINEAR, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    double g = 0.05, y = 0.003;
    ws_wheel_contacts L, R, C;
    ws_wsc_geometry(m, 0, 0, 0, &C, NULL);
    double r0 = C.c[0].r; /* rolling radius at y = 0 (the knife meets the cone 32.5 mm inside the tape circle) */
    ws_wsc_geometry(m, 0, y, 0, &L, NULL);
    ws_wsc_geometry(m, 1, y, 0, &R, NULL);
    CHECK(L.n == 1 && R.n == 1);
    CHECK_NEAR(L.c[0].r - R.c[0].r, 2 * g * y, 1e-12);
    CHECK_NEAR(L.c[0].delta, atan(g), 1e-12);
    CHECK_NEAR(R.c[0].delta, atan(g), 1e-12);
    ws_wsc_state s = {.y = y, .z = -2e-5, .vx = 10, .spin = 10 / r0};
    ws_wsc_result o;
    CHECK(ws_wsc_eval(m, &s, &o) == WS_OK);
    CHECK(o.n[0] == 1 && o.n[1] == 1);
    CHECK_NEAR(o.p[0][0].xi, (r0 - o.p[0][0].r) / r0, 1e-12);
    CHECK_NEAR(o.p[0][0].xi, -g * y / r0, 1e-9); /* knife point found by bisection; linear table */
    CHECK_NEAR(o.p[1][0].xi, +g * y / r0, 1e-9);
    s = (ws_wsc_state){.y = 0, .z = -2e-5, .yaw = 5e-3, .vx = 10, .spin = 10 / r0};
    ws_wsc_eval(m, &s, &o);
    for (int k = 0; k < 2; k++) {
        CHECK_REL(o.p[k][0].eta, -5e-3 / cos(atan(g)), 1e-4);
    }
    s.yaw = 0;
    ws_wsc_eval(m, &s, &o);
    CHECK_NEAR(o.p[0][0].phi, -sin(atan(g)) / r0, 1e-12);
    CHECK_NEAR(o.p[1][0].phi, +sin(atan(g)) / r0, 1e-12);
    done(m, w, r);
}

/* S1002/UIC60: the right wheel is the mirror image of the left, so a mirrored state (y, roll, yaw,
 * vy, wroll, wyaw negated) gives mirrored outputs: N, pen, delta, r, yw, xi, Fx equal; eta, phi, Fy,
 * Mz opposite; F_y and M_x, M_z opposite. One table serves both wheels, so up to rounding (1e-9
 * relative to the largest force, 1e-12 on creepages). */
TEST(s1002_mirror_symmetry) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.004, WS_CREEP_POLACH, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    const ws_geom *g = ws_wsc_get_geom(m);
    for (int i = 0; i < 5; i++) {
        double y = -3e-3 + 1.5e-3 * i;
        ws_rigid rig;
        ws_error e;
        CHECK(ws_geom_rigid(g, y, &rig, &e) == WS_OK);
        ws_wsc_state s = {.y = y, .z = rig.zc - 0.46 - 2e-5, .roll = rig.roll + 1e-5, .yaw = 3e-3, .vx = 20,
                          .vy = 0.01, .vz = 0.001, .wroll = 0.01, .wyaw = 0.02, .spin = 20 / 0.46 * 1.0005};
        ws_wsc_state t = s;
        t.y = -s.y; t.roll = -s.roll; t.yaw = -s.yaw; t.vy = -s.vy; t.wroll = -s.wroll; t.wyaw = -s.wyaw;
        ws_wsc_result a, b;
        ws_wsc_eval(m, &s, &a);
        ws_wsc_eval(m, &t, &b);
        for (int k = 0; k < 2; k++) {
            CHECK(a.n[k] == b.n[1 - k] && a.n[k] > 0);
            for (int q = 0; q < a.n[k] && q < b.n[1 - k]; q++) {
                const ws_wsc_point *P = &a.p[k][q], *Q = &b.p[1 - k][q];
                double tol = 1e-9 * P->N;
                CHECK_NEAR(P->N, Q->N, tol);
                CHECK_NEAR(P->delta, Q->delta, 1e-12);
                CHECK_NEAR(P->yw, Q->yw, 1e-12);
                CHECK_NEAR(P->xi, Q->xi, 1e-12);
                CHECK_NEAR(P->eta, -Q->eta, 1e-12);
                CHECK_NEAR(P->phi, -Q->phi, 1e-12);
                CHECK_NEAR(P->Fx, Q->Fx, tol);
                CHECK_NEAR(P->Fy, -Q->Fy, tol);
                CHECK_NEAR(P->F[1], -Q->F[1], tol);
            }
        }
        double tol = 1e-9 * fabs(a.F[2]);
        CHECK_NEAR(a.F[0], b.F[0], tol);
        CHECK_NEAR(a.F[1], -b.F[1], tol);
        CHECK_NEAR(a.F[2], b.F[2], tol);
        CHECK_NEAR(a.M[0], -b.M[0], tol);
        CHECK_NEAR(a.M[1], b.M[1], tol);
        CHECK_NEAR(a.M[2], -b.M[2], tol);
    }
    done(m, w, r);
}

/* A rail that has yielded outwards by d (ws_wsc_state.rail_dy, compliant rails) is, for its own
 * wheel, the wheelset shifted by d towards the other rail: the left wheel's points at (y, rail_dy
 * {d, 0}) are those at (y - d, rail_dy 0), up to rounding (the lookup sees the same outward shift;
 * the contact point and the creepages depend on the wheel's own position yw, which is the same),
 * and the right wheel's are those of the unyielded state. S1002/UIC60 at y = 2, 4.5 and 7.2 mm
 * (the tread at 1.4 and 3.9 mm out, the flank), d = 0.6 mm; the roll stays inside the table band. */
TEST(rail_yield_is_its_wheels_shift) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.012, WS_CREEP_POLACH, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    const ws_geom *g = ws_wsc_get_geom(m);
    const double ys[] = {2e-3, 4.5e-3, 7.2e-3}, d = 0.6e-3;
    for (int i = 0; i < 3; i++) {
        ws_rigid rig;
        ws_error e;
        CHECK(ws_geom_rigid(g, ys[i] - d, &rig, &e) == WS_OK);
        ws_wsc_state s = {.y = ys[i], .z = rig.zc - 0.46 - 2e-5, .roll = rig.roll, .yaw = 1e-3, .vx = 20,
                          .spin = 20 / 0.46, .rail_dy = {d, 0}};
        ws_wsc_state t = s, u = s;
        t.y = ys[i] - d;
        t.rail_dy[0] = 0;
        u.rail_dy[0] = 0;
        ws_wsc_result a, b, c;
        ws_wsc_eval(m, &s, &a);
        ws_wsc_eval(m, &t, &b);
        ws_wsc_eval(m, &u, &c);
        fprintf(stderr, "y %.1f mm: left points %d (delta %.3f rad), right %d\n", ys[i] * 1e3, a.n[0], a.p[0][0].delta, a.n[1]);
        CHECK(a.n[0] == b.n[0] && a.n[0] > 0);
        for (int q = 0; q < a.n[0] && q < b.n[0]; q++) {
            const ws_wsc_point *P = &a.p[0][q], *Q = &b.p[0][q];
            const double tol = 1e-9 * fmax(P->N, 1.0);
            CHECK_NEAR(P->N, Q->N, tol);
            CHECK_NEAR(P->delta, Q->delta, 1e-12);
            CHECK_NEAR(P->yw, Q->yw, 1e-12);
            CHECK_NEAR(P->Fy, Q->Fy, tol);
        }
        CHECK(a.n[1] == c.n[1]);
        for (int q = 0; q < a.n[1] && q < c.n[1]; q++) CHECK(a.p[1][q].N == c.p[1][q].N);
    }
    done(m, w, r);
}

/* One wheel re-evaluated against its moved rail (ws_wsc_eval_wheel, compliant rails' iteration)
 * gives the bits of a whole evaluation at the new yields: the moved wheel's points, the other's kept,
 * the resultant summed in the same order. Exact (memcmp): the same operations on the same inputs.
 * Poses on the tread and on the flange (both wheels loaded, one on its flange). */
TEST(one_wheel_evaluation_equals_the_whole) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.012, WS_CREEP_POLACH, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    const ws_geom *g = ws_wsc_get_geom(m);
    const double ys[] = {1e-3, 7.0e-3};
    for (int i = 0; i < 2; i++)
        for (int side = 0; side < 2; side++) {
            ws_rigid rig;
            ws_error e;
            CHECK(ws_geom_rigid(g, ys[i], &rig, &e) == WS_OK);
            ws_wsc_state s = {.y = ys[i], .z = rig.zc - 0.46 - 3e-5, .roll = rig.roll, .yaw = 2e-3, .vx = 20,
                              .spin = 20 / 0.46, .vy = 0.01, .rail_dy = {0.2e-3, 0.1e-3}, .spec_gap = 1e-3, .spec_N = 5e4};
            ws_wsc_result whole, part;
            ws_wsc_eval(m, &s, &part);
            s.rail_dy[side] += 0.05e-3; /* the one rail moves on */
            ws_wsc_eval(m, &s, &whole);
            ws_wsc_eval_wheel(m, &s, side, &part);
            CHECK(whole.n[0] > 0 && whole.n[1] > 0);
            CHECK(memcmp(&whole, &part, sizeof whole) == 0);
        }
    done(m, w, r);
}

/* At a table node the normal force is Hertz from the approach with the node's own A, B (ws_hertz_shape
 * recomputed here): 1e-9 relative (the same formulas, rounding only). kn = 1.5 N / pen exactly. */
TEST(normal_force_is_hertz) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.002, WS_CREEP_LINEAR, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    const ws_wsc_params *p = ws_wsc_get_params(m);
    ws_rigid rig;
    ws_error e;
    ws_geom_rigid(ws_wsc_get_geom(m), 0.001, &rig, &e);
    /* a node: y = 1 mm, and the roll at the node's rigid value (Delta roll = 0) */
    ws_wsc_state s = {.y = 0.001, .z = rig.zc - 0.46 - 3e-5, .roll = rig.roll, .vx = 10, .spin = 10 / 0.46};
    ws_wsc_result o;
    ws_wsc_eval(m, &s, &o);
    ws_wheel_contacts L;
    ws_wsc_geometry(m, 0, s.y, s.roll, &L, NULL);
    CHECK(o.n[0] >= 1);
    const ws_wsc_point *P = &o.p[0][0];
    int k = 0;
    for (int i = 0; i < L.n; i++) if (fabs(L.c[i].yw - P->yw) < fabs(L.c[k].yw - P->yw)) k = i;
    ws_hertz_shape_t sh;
    CHECK(ws_hertz_shape(L.c[k].A, L.c[k].B, p->E, p->nu, &sh) == WS_OK);
    ws_hertz h;
    ws_hertz_from_approach(&sh, P->pen, &h);
    CHECK_REL(P->N, h.N, 1e-9);
    CHECK_REL(P->a, h.a, 1e-9);
    CHECK_REL(P->b, h.b, 1e-9);
    CHECK_REL(P->kn, 1.5 * P->N / P->pen, 1e-12);
    CHECK_NEAR(P->pen, -(L.c[k].gap + s.z) * cos(L.c[k].delta), 1e-15);
    done(m, w, r);
}

/* Cylinder (cone:0) on knives: delta = 0, so without yaw rate the spin creepage is 0 and Kalker's
 * linear law is Fx = -f11 xi, Fy = -f22 eta (1e-12 relative: the same products). FASTSIM at small
 * creepage (1e-5) reproduces the linear theory within 1 % (its flexibilities are set from C11, C22). */
TEST(linear_range_creep) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("cone:0", "knife", 0.002, WS_CREEP_LINEAR, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    ws_wsc_state s = {.y = 0, .z = -3e-5, .yaw = 1e-5, .vx = 10, .spin = 10 / 0.46 * (1 - 1e-5)};
    ws_wsc_result o, f;
    ws_wsc_eval(m, &s, &o);
    ws_wsc_eval_law(m, WS_CREEP_FASTSIM, &s, &f);
    for (int k = 0; k < 2; k++) {
        const ws_wsc_point *P = &o.p[k][0];
        CHECK_NEAR(P->phi, 0, 1e-15);
        CHECK(fabs(P->xi) > 5e-6 && fabs(P->eta) > 5e-6);
        CHECK_REL(P->Fx, -P->f11 * P->xi, 1e-12);
        CHECK_REL(P->Fy, -P->f22 * P->eta, 1e-12);
        CHECK_REL(f.p[k][0].Fx, P->Fx, 0.01);
        CHECK_REL(f.p[k][0].Fy, P->Fy, 0.01);
    }
    done(m, w, r);
}

/* Large creepage (yaw 50 mrad): the tangential force saturates at mu N: SHE exactly (u >= 3), FASTSIM
 * within 1 % (grid), Polach between 0.9 and 1 mu N (asymptotic approach). */
TEST(saturation_mu_n) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.002, WS_CREEP_SHE, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    ws_rigid rig;
    ws_error e;
    ws_geom_rigid(ws_wsc_get_geom(m), 0, &rig, &e);
    ws_wsc_state s = {.y = 0, .z = rig.zc - 0.46 - 3e-5, .roll = 0, .yaw = 0.05, .vx = 10, .spin = 10 / 0.46};
    const double lo[4] = {0, 1 - 1e-12, 0.99, 0.9}, hi[4] = {0, 1 + 1e-12, 1.01, 1 + 1e-12};
    for (int law = WS_CREEP_SHE; law <= WS_CREEP_POLACH; law++) {
        ws_wsc_result o;
        ws_wsc_eval_law(m, law, &s, &o);
        for (int k = 0; k < 2; k++)
            for (int q = 0; q < o.n[k]; q++) {
                const ws_wsc_point *P = &o.p[k][q];
                double u = hypot(P->Fx, P->Fy) / (0.3 * P->N);
                if (!(u >= lo[law] && u <= hi[law])) fprintf(stderr, "law %d: |F|/(mu N) = %.6f\n", law, u);
                CHECK(u >= lo[law] && u <= hi[law]);
            }
    }
    done(m, w, r);
}

/* Table interpolation error on the tread (|y| <= 3 mm), roll within 0.2 mrad of the rigid roll
 * (elastic deflections are ~0.1 mrad): the lowest interpolated gap of the branches of weight >= 0.5
 * (those present at corners carrying at least half the bilinear weight) against ws_geom_wheel's
 * lowest minimum, both wheels. Measures 20 um; bound 25 um. All large errors lie at
 * y = +-0.40..0.65 mm (contact at yw ~ -8.5 mm), where a second tread minimum vanishes inside a
 * cell (docs/contact-validation.md); elsewhere p99 0.1 um. Over all branches, the faded ones
 * included, it is 56 um: a faded branch takes its corners' values without extrapolation, but
 * carries its force only by its weight. The tread is not refined exactly (contact angle < 15 deg);
 * the flange region is (p99 0.1 um). */
TEST(table_error_tread) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.0045, WS_CREEP_LINEAR, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    const ws_geom *g = ws_wsc_get_geom(m);
    unsigned long x = 987654321UL;
    double worst = 0, worst_all = 0;
    for (int k = 0; k < 200; k++) {
        x = x * 6364136223846793005UL + 1442695040888963407UL;
        double u1 = (double)(x >> 11) / 9007199254740992.0;
        x = x * 6364136223846793005UL + 1442695040888963407UL;
        double u2 = (double)(x >> 11) / 9007199254740992.0;
        double y = (2 * u1 - 1) * 3e-3;
        ws_rigid rig;
        ws_error e;
        if (ws_geom_rigid(g, y, &rig, &e)) continue;
        double roll = rig.roll + (2 * u2 - 1) * 2e-4;
        for (int side = 0; side < 2; side++) {
            ws_wheel_contacts a, b;
            ws_geom_wheel(g, side, y, roll, 0.46, &a);
            double wb[WS_GEOM_MAX_CONTACTS];
            ws_wsc_geometry(m, side, y, roll, &b, wb);
            double gmin = INFINITY, gw = INFINITY;
            for (int i = 0; i < b.n; i++) {
                if (b.c[i].gap < gmin) gmin = b.c[i].gap;
                if (wb[i] >= 0.5 && b.c[i].gap < gw) gw = b.c[i].gap;
            }
            if (fabs(gmin - a.c[0].gap) > worst_all) worst_all = fabs(gmin - a.c[0].gap);
            if (fabs(gw - a.c[0].gap) > worst) worst = fabs(gw - a.c[0].gap);
        }
    }
    fprintf(stderr, "tread table error: max %.3g um (branches of weight >= 0.5), %.3g um (all)\n", worst * 1e6, worst_all * 1e6);
    CHECK(worst < 25e-6);
    done(m, w, r);
}

/* 1 if ws_wsc_eval puts a point with contact angle > 45 deg on the left wheel at shift y, the wheelset
 * at its rigid roll and height (ws_geom_rigid) pressed down by dz. */
static int left_flange_point(const ws_wsc_model *m, double y, double dz) {
    ws_rigid rig;
    ws_error e;
    if (ws_geom_rigid(ws_wsc_get_geom(m), y, &rig, &e)) return -1;
    ws_wsc_state s = {.y = y, .z = rig.zc - 0.46 - dz, .roll = rig.roll, .vx = 10, .spin = 10 / 0.46};
    ws_wsc_result o;
    ws_wsc_eval(m, &s, &o);
    for (int q = 0; q < o.n[0]; q++)
        if (o.p[0][q].delta > 45.0 * M_PI / 180 && o.p[0][q].N > 0) return 1;
    return 0;
}

/* S1002/UIC60 1:40: flange contact (a point above 45 deg) appears in ws_wsc_eval at the shift where
 * the rigid geometry table puts it (ws_geom_table y_flange), the wheelset pressed 2 um below its
 * rigid height (a light contact, so the elastic onset is close to the rigid one). Bisected to
 * 0.1 um; tolerance 10 um (measured 0.9 um; 5.6 um since the faded branches,
 * docs/contact-validation.md): the flange gap falls ~1.5 um per um of shift there, so 2 um of pressing
 * moves the onset by ~1.3 um, and the refined table is exact to ~0.1 um in gap (p99) but up to 0.1 mm
 * off in a few states between 6.21 and 6.34 mm (docs/contact-validation.md). */
TEST(flange_onset_at_y_flange) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.008, WS_CREEP_LINEAR, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    ws_geom_table *t = NULL;
    ws_error e;
    CHECK(ws_geom_table_build(ws_wsc_get_geom(m), 0.008, 1e-4, &t, &e) == WS_OK);
    if (!t) { done(m, w, r); return; }
    double a = t->y_flange[0] - 3e-4, b = t->y_flange[0] + 3e-4;
    CHECK(left_flange_point(m, a, 2e-6) == 0);
    CHECK(left_flange_point(m, b, 2e-6) == 1);
    while (b - a > 1e-7) {
        double c = 0.5 * (a + b);
        if (left_flange_point(m, c, 2e-6) == 1) b = c; else a = c;
    }
    fprintf(stderr, "flange onset: eval %.4f mm, rigid table %.4f mm\n", b * 1e3, t->y_flange[0] * 1e3);
    CHECK_NEAR(b, t->y_flange[0], 1e-5);
    ws_geom_table_free(t);
    done(m, w, r);
}

/* Continuity of the total normal force (ridge rule, wheelset_contact.h): the left wheel's vertical
 * normal force sum N cos(delta) scanned over y 4.5..7.5 mm in 1 um steps (tread, gauge corner,
 * flange onset at ~6.25 mm), the wheelset at its rigid roll (+0 and +0.4 mrad) and 10, 30, 90 um
 * below its rigid height (rigid values interpolated linearly from a 0.1 mm ws_geom_table), and
 * over z in 1 um steps to 200 um at five shifts. Measured: the largest change per 1 um of y is
 * 7.97 kN (90 um pressing; 4.05 kN at 30 um), right after the rigid table's node y = 6.2 mm: the
 * scan path's roll and height have a kink there, and along it the exact gauge-corner gap rises
 * 89 um in 12 um of y (the refined table gap equals the exact one), so it is the geometry's slope,
 * not a jump (the steps around it change smoothly). Per 1 um of z 1.16 kN (the Hertz stiffness at
 * ~150 kN). Bounds 9 kN / 1.3 kN. Before the union-of-corners branches and the ridge rule on the
 * interpolated branches the y figure was 11.3 kN at y = 4.896 mm: the 1 mm cap of the deepest
 * minimum's ridge depth, interpolated over a cell to a node where the tread minimum is secondary,
 * ramped the tread point's penetration down by ~10 um per um of y. */
TEST(normal_force_continuity) {
    ws_profile *w, *r;
    ws_wsc_model *m = make("s1002", "uic60", 0.008, WS_CREEP_LINEAR, &w, &r);
    CHECK(m != NULL);
    if (!m) return;
    ws_geom_table *t = NULL;
    ws_error e;
    CHECK(ws_geom_table_build(ws_wsc_get_geom(m), 0.008, 1e-4, &t, &e) == WS_OK);
    if (!t) { done(m, w, r); return; }
    double worst_y = 0, worst_z = 0;
    for (int iz = 0; iz < 3; iz++)
        for (int ir = 0; ir < 2; ir++) {
            double prev = NAN;
            for (int i = 0; i <= 3000; i++) {
                double y = 4.5e-3 + i * 1e-6;
                ws_rigid rg;
                ws_geom_table_lookup(t, y, &rg);
                ws_wsc_state s = {.y = y, .z = rg.zc - 0.46 - (iz == 0 ? 1e-5 : iz == 1 ? 3e-5 : 9e-5),
                                  .roll = rg.roll + 4e-4 * ir, .vx = 10, .spin = 10 / 0.46};
                ws_wsc_result o;
                ws_wsc_eval(m, &s, &o);
                double Fz = 0;
                for (int q = 0; q < o.n[0]; q++) Fz += o.p[0][q].N * cos(o.p[0][q].delta);
                if (i && fabs(Fz - prev) > worst_y) worst_y = fabs(Fz - prev);
                prev = Fz;
            }
        }
    for (int k = 0; k < 5; k++) {
        double y = 5.5e-3 + k * 3e-4, prev = NAN;
        ws_rigid rg;
        ws_geom_table_lookup(t, y, &rg);
        for (int i = 0; i <= 200; i++) {
            ws_wsc_state s = {.y = y, .z = rg.zc - 0.46 - i * 1e-6, .roll = rg.roll, .vx = 10, .spin = 10 / 0.46};
            ws_wsc_result o;
            ws_wsc_eval(m, &s, &o);
            double Fz = 0;
            for (int q = 0; q < o.n[0]; q++) Fz += o.p[0][q].N * cos(o.p[0][q].delta);
            if (i && fabs(Fz - prev) > worst_z) worst_z = fabs(Fz - prev);
            prev = Fz;
        }
    }
    fprintf(stderr, "normal force: largest change %.0f N per um of y, %.0f N per um of z\n", worst_y, worst_z);
    CHECK(worst_y < 9e3);
    CHECK(worst_z < 1.3e3);
    ws_geom_table_free(t);
    done(m, w, r);
}
