/* Scenario reader: values, defaults, --set overrides and error locations (file:line:col).
 * Values are parsed decimals scaled to SI, so 1e-12 relative tolerances cover binary rounding. */
#include <unistd.h>

#include "test.h"
#include "wagonsim/creep.h"
#include "wagonsim/scenario.h"

static ws_scenario S; /* large: keep it off the stack */

/* Writes text to a fresh temporary .yaml file; returns its path (static buffer per call slot). */
static const char *tmp_yaml(const char *text) {
    static char paths[8][64];
    static int slot;
    char *p = paths[slot++ % 8];
    snprintf(p, 64, "/tmp/ws_test_XXXXXX.yaml");
    int fd = mkstemps(p, 5);
    if (fd < 0) return NULL;
    FILE *fp = fdopen(fd, "w");
    fputs(text, fp);
    fclose(fp);
    return p;
}

static int load(const char *text, const char *const *sets, int nsets, ws_error *e) {
    const char *p = tmp_yaml(text);
    int rc = ws_scenario_load(p, sets, nsets, &S, e);
    remove(p);
    return rc;
}

TEST(default_scenario) {
    ws_error e;
    CHECK(ws_scenario_load("scenarios/default.yaml", NULL, 0, &S, &e) == WS_OK);
    CHECK_REL(S.speed, 19.0, 1e-12);
    CHECK_REL(S.radius, 350.0, 1e-12);
    CHECK_NEAR(tan(S.cant), 0.1045, 1e-7); /* the file gives atan(0.1045) to 7 digits in deg */
    CHECK(S.direction == WS_DIR_RIGHT);
    CHECK_REL(S.load_mass, 70e3, 1e-12);
    CHECK_REL(S.load_cg_z, 2.0, 1e-12);
    CHECK_REL(S.vehicle.carbody.mass, 16188.0, 1e-12);
    CHECK_REL(S.vehicle.centre_distance, 9.2, 1e-12);
    CHECK_REL(S.vehicle.contact_distance, 1.5, 1e-12);
    CHECK_REL(S.gauge, 1.435, 1e-12); /* a default */
    CHECK_STR_CONTAINS(S.origin[0], "scenarios/default.yaml:3:10");
}

TEST(shipped_scenarios_load) {
    const char *files[] = {"scenarios/default.yaml", "scenarios/r600.yaml", "scenarios/tangent.yaml"};
    for (int i = 0; i < 3; i++) {
        ws_error e;
        int rc = ws_scenario_load(files[i], NULL, 0, &S, &e);
        if (rc) fprintf(stderr, "%s\n", e.msg);
        CHECK(rc == WS_OK);
    }
    CHECK(isinf(S.radius) && S.cant == 0.0);
}

TEST(cant_as_height_or_angle) {
    ws_error e;
    CHECK(load("track: {radius: 400m, cant: 150mm}\n", NULL, 0, &e) == WS_OK);
    CHECK_REL(S.cant, asin(0.1), 1e-12); /* sin(alpha) = h / 1500 mm */
    /* cant_base given after cant in the file still applies to it */
    CHECK(load("track:\n  radius: 400m\n  cant: 143.5mm\n  cant_base: 1435mm\n", NULL, 0, &e) == WS_OK);
    CHECK_REL(S.cant, asin(0.1), 1e-12);
    CHECK(load("track: {radius: 400m, cant: 6deg}\n", NULL, 0, &e) == WS_OK);
    CHECK_REL(S.cant, 6 * M_PI / 180, 1e-12);
}

TEST(set_overrides) {
    ws_error e;
    const char *sets[] = {"speed=72km/h", "load.cg.y=100mm", "vehicle.bogie.wheelbase=1.9m",
                          "track.direction=left", "contact.creep=fastsim"};
    CHECK(ws_scenario_load("scenarios/default.yaml", sets, 5, &S, &e) == WS_OK);
    CHECK_REL(S.speed, 20.0, 1e-12);
    CHECK_REL(S.load_cg_y, 0.1, 1e-12);
    CHECK_REL(S.vehicle.wheelbase, 1.9, 1e-12);
    CHECK(S.direction == WS_DIR_LEFT);
    CHECK(S.creep == WS_CREEP_FASTSIM);
    CHECK_STR_CONTAINS(S.origin[1], "--set speed=72km/h");
    /* ws_scenario_set, as a sweep uses it, and ws_scenario_get */
    CHECK(ws_scenario_set(&S, "load.cg.z", "2.2m", "sweep", &e) == WS_OK);
    double z;
    CHECK(ws_scenario_get(&S, "load.cg.z", &z, &e) == WS_OK);
    CHECK_REL(z, 2.2, 1e-12);
}

TEST(set_errors) {
    ws_error e;
    const char *bad1[] = {"speeed=10m/s"};
    CHECK(ws_scenario_load("scenarios/default.yaml", bad1, 1, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "--set speeed=10m/s: unknown key 'speeed'");
    CHECK_STR_CONTAINS(e.msg, "did you mean 'speed'");
    const char *bad2[] = {"speed=10m"};
    CHECK(ws_scenario_load("scenarios/default.yaml", bad2, 1, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "--set speed=10m: speed: '10m' is a length (m), expected a velocity (m/s)");
    const char *bad3[] = {"speed"};
    CHECK(ws_scenario_load("scenarios/default.yaml", bad3, 1, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "expected key=value");
    const char *bad4[] = {"contact.mu=2"};
    CHECK(ws_scenario_load("scenarios/default.yaml", bad4, 1, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "allowed 0  to 1.5");
    const char *bad5[] = {"vehicle=nosuchwagon"};
    CHECK(ws_scenario_load("scenarios/default.yaml", bad5, 1, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "nosuchwagon.yaml: cannot open");
}

TEST(file_errors_name_line_and_column) {
    ws_error e;
    struct { const char *yaml; const char *msg; } cases[] = {
        {"speed: 19m/s\nload:\n  mas: 70t\n", ":3:3: unknown key 'load.mas' (did you mean 'load.mass'?)"},
        {"speed: 19m\n", ":1:8: speed: '19m' is a length (m), expected a velocity (m/s)"},
        {"speed: 19m/s\ntrack:\n  radius: 20m\n", ":3:11: track.radius: '20m' is out of range: allowed >= 100 m or inf"},
        {"speed: [1, 2]\n", ":1:1: 'speed' does not take a list"},
        {"track: 350m\n", ":1:8: 'track' is a group of keys, not a single value"},
        {"speed: {a: 1}\n", ":1:1: 'speed' takes a single value, not a mapping"},
        {"speed: 19m/s\n  bad indent: [\n", ":2:13: malformed YAML: invalid multiline plain key"},
        {"track: {direction: up}\n", "'up' is not one of left|right"},
        {"- 1\n- 2\n", ":1:1: a scenario is a mapping"},
        {"load: {cg: {y: 1.6m}}\n", "puts the cargo outside the body"},
        {"load: {cg: {z: 0.5m}}\n", "is below the body floor"},
        {"track: {radius: inf, cant: 100mm}\n", "track.cant on tangent track"},
        {"speed: 19m/s\nspeed: 20m/s\n", ":2:1: duplicate key 'speed'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int rc = load(cases[i].yaml, NULL, 0, &e);
        CHECK(rc == WS_EINPUT);
        CHECK_STR_CONTAINS(e.msg, cases[i].msg);
        CHECK_STR_CONTAINS(e.msg, "/tmp/ws_test_");
    }
}

TEST(vehicle_overrides_in_file) {
    ws_error e;
    CHECK(load("vehicle: {asset: c70h, bogie: {wheelbase: 1.75m}}\n", NULL, 0, &e) == WS_OK);
    CHECK_REL(S.vehicle.wheelbase, 1.75, 1e-12);
    CHECK_REL(S.vehicle.centre_distance, 9.2, 1e-12); /* the rest from the asset */
    CHECK(load("vehicle: {asset: c70h, bogie: {whelbase: 1.75m}}\n", NULL, 0, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "unknown key 'vehicle.bogie.whelbase'");
}

TEST(asset_missing_key_is_named) {
    /* An asset with a key removed: the message names the asset file and the key. */
    FILE *in = fopen("assets/vehicles/c70h.yaml", "r");
    CHECK(in != NULL);
    if (!in) return;
    char path[] = "/tmp/ws_asset_XXXXXX.yaml";
    int fd = mkstemps(path, 5);
    FILE *out = fdopen(fd, "w");
    char line[512];
    while (fgets(line, sizeof line, in))
        if (!strstr(line, "wheelbase:")) fputs(line, out);
    fclose(in);
    fclose(out);
    char yaml[256];
    snprintf(yaml, sizeof yaml, "vehicle: %s\n", path);
    ws_error e;
    CHECK(load(yaml, NULL, 0, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, path);
    CHECK_STR_CONTAINS(e.msg, "missing key 'bogie.wheelbase'");
    remove(path);
}

TEST(section_list) {
    ws_error e;
    const char *y = "track:\n  sections:\n    - {type: tangent, length: 50m}\n"
                    "    - {type: transition, length: 70m, radius: 400m, cant: 100mm, direction: left}\n"
                    "    - {type: curve, length: 200m, radius: 400m, cant: 100mm, direction: left}\n";
    CHECK(load(y, NULL, 0, &e) == WS_OK);
    CHECK(S.nsections == 3);
    CHECK(S.sections[1].kind == WS_SEC_TRANSITION && S.sections[1].direction == WS_DIR_LEFT);
    CHECK_REL(S.sections[2].radius, 400, 1e-12);
    CHECK_REL(S.sections[2].cant, asin(0.1 / 1.5), 1e-12);
    CHECK(isinf(S.sections[0].radius));
    /* --set of a section field, and appending a section */
    const char *sets[] = {"track.sections.2.length=300m", "track.sections.3.type=tangent"};
    const char *p = tmp_yaml(y);
    CHECK(ws_scenario_load(p, sets, 2, &S, &e) == WS_OK);
    remove(p);
    CHECK_REL(S.sections[2].length, 300, 1e-12);
    CHECK(S.nsections == 4 && S.sections[3].kind == WS_SEC_TANGENT);
    CHECK(load("track:\n  sections:\n    - {type: bend}\n", NULL, 0, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, ":3:14: track.sections[].type: 'bend' is not one of tangent|transition|curve");
}

TEST(print_lists_every_key) {
    ws_error e;
    CHECK(ws_scenario_load("scenarios/default.yaml", NULL, 0, &S, &e) == WS_OK);
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    ws_scenario_print(&S, fp);
    fclose(fp);
    CHECK_STR_CONTAINS(buf, "speed                                        19 m/s");
    CHECK_STR_CONTAINS(buf, "vehicle.suspension.wedge.angle");
    CHECK_STR_CONTAINS(buf, "track.gauge                                  1.435 m");
    CHECK_STR_CONTAINS(buf, "# default:");
    free(buf);
}

/* Found by fuzzing: libfyaml 0.7.12 loops forever on a '%' directive with invalid UTF-8 bytes.
 * The reader checks the text first and names the first bad byte. */
TEST(invalid_utf8_and_control_bytes_refused) {
    ws_error e;
    const char hang[] = "%peed:\365\365\365 19m/s\n";
    CHECK(ws_scenario_load_buffer("x.yaml", hang, sizeof hang - 1, NULL, 0, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "x.yaml:1:7: not valid UTF-8");
    const char nul[] = "speed: 19m/s\nload:\n  mass: 7\0t\n";
    CHECK(ws_scenario_load_buffer("x.yaml", nul, sizeof nul - 1, NULL, 0, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "x.yaml:3:10:");
    const char ok[] = "# cargo \xc2\xb5m and \xe8\xb4\xa7\xe8\xbd\xa6\nspeed: 19m/s\n"; /* valid UTF-8 comments */
    CHECK(ws_scenario_load_buffer("x.yaml", ok, sizeof ok - 1, NULL, 0, &S, &e) == WS_OK);
    CHECK(ws_scenario_load_buffer("x.yaml", "", 0, NULL, 0, &S, &e) == WS_EINPUT);
    CHECK_STR_CONTAINS(e.msg, "x.yaml: empty file");
}

/* The defaults that follow the track (docs/track.md): rigid rails and a 2 ms step on design track;
 * on irregular track compliant rails (WS_RAIL_KY_IRREGULAR) and 1 ms; 1 ms on compliant rails of
 * any track. A value the user gives is kept, and a default follows a later change of the track that
 * makes it irregular, as a sweep's axis does, and stays through a scale of 0 (one model over a sweep
 * of the scale). Exact values (they are set, not computed). */
TEST(default_step_follows_the_track) {
    ws_error e;
    const char *irr[] = {"track.irregularity.spectrum=fra-5", "track.rail_ky=32MN/m", "run.dt=0.8ms"};
    CHECK(ws_scenario_load("scenarios/default.yaml", NULL, 0, &S, &e) == WS_OK);
    CHECK(S.dt == 2e-3 && isinf(S.rail_ky));
    CHECK(ws_scenario_load("scenarios/default.yaml", irr, 1, &S, &e) == WS_OK);
    CHECK(S.dt == 1e-3 && S.rail_ky == WS_RAIL_KY_IRREGULAR);
    CHECK(ws_scenario_load("scenarios/default.yaml", irr, 2, &S, &e) == WS_OK);
    CHECK(S.dt == 1e-3);
    char *txt = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&txt, &len);
    ws_scenario_print(&S, fp);
    fclose(fp);
    CHECK(txt && strstr(txt, "default on irregular track (flange impacts need 1 ms") != NULL); /* show says why */
    free(txt);
    CHECK(ws_scenario_load("scenarios/default.yaml", irr, 3, &S, &e) == WS_OK);
    CHECK(S.dt == 0.8e-3);
    CHECK(ws_scenario_load("scenarios/default.yaml", irr + 1, 1, &S, &e) == WS_OK); /* compliant, design track */
    CHECK(S.dt == 1e-3 && S.rail_ky == 32e6);
    const char *rigid[] = {"track.irregularity.spectrum=fra-5", "track.rail_ky=inf"}; /* rigid rails kept */
    CHECK(ws_scenario_load("scenarios/default.yaml", rigid, 2, &S, &e) == WS_OK);
    CHECK(S.dt == 1e-3 && isinf(S.rail_ky));
    /* a sweep's axis turns the irregularity on over a design-track base: the defaults follow */
    CHECK(ws_scenario_load("scenarios/default.yaml", NULL, 0, &S, &e) == WS_OK);
    CHECK(ws_scenario_set(&S, "track.irregularity.spectrum", "fra-5", "--axis", &e) == WS_OK);
    CHECK(S.dt == 1e-3 && S.rail_ky == WS_RAIL_KY_IRREGULAR);
    /* a scale axis through 0 keeps them: one model over the sweep */
    CHECK(ws_scenario_set(&S, "track.irregularity.scale", "0", "--axis", &e) == WS_OK);
    CHECK(S.dt == 1e-3 && S.rail_ky == WS_RAIL_KY_IRREGULAR);
}
