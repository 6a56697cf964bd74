/* Scenario and vehicle asset reader: one schema table drives YAML reading, --set overrides,
 * validation and `show`. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>

#include <libfyaml.h>

#include "wagonsim/scenario.h"
#include "wagonsim/spectrum.h"
#include "wagonsim/units.h"
#include "core/text.h"
#include "input/yaml.h"

enum field_kind { F_QTY, F_CANT, F_ENUM, F_STR, F_SEQ };
enum {
    F_INF = 1u << 0,   /* +inf allowed */
    F_ASSET = 1u << 1, /* vehicle asset value: required in the asset file, no default */
    F_GT = 1u << 2,    /* strictly greater than lo */
    F_WS = 1u << 3,    /* asset value a single-wheelset asset (vehicle.kind: wheelset) needs too */
};

typedef struct field {
    const char *key;      /* dotted path; sequence elements as "track.sections[].length" */
    int kind;             /* enum field_kind */
    ws_dim dim;           /* F_QTY: expected dimension */
    double lo, hi;        /* allowed range in SI (inclusive unless F_GT) */
    unsigned flags;
    size_t off;           /* offset in ws_scenario, or in ws_section_def for element fields */
    const char *choices;  /* F_ENUM: "a|b|c", value = index (with enum_vals) */
    const int *enum_vals; /* F_ENUM: stored value of each choice */
    const char *def;      /* default, as text; NULL for asset values */
    const char *doc;      /* what it is */
} field;

#define S(m) offsetof(ws_scenario, m)
#define V(m) (offsetof(ws_scenario, vehicle) + offsetof(ws_vehicle, m))
#define E(m) offsetof(ws_section_def, m)
#define L WS_DIM_LENGTH
#define BIG 1e30
#define WS_STR_(x) #x
#define WS_STR(x) WS_STR_(x)

static const int DIR_VALS[] = {WS_DIR_LEFT, WS_DIR_RIGHT};
static const int SEC_VALS[] = {WS_SEC_TANGENT, WS_SEC_TRANSITION, WS_SEC_CURVE};
static const int KIND_VALS[] = {WS_VEHICLE_WAGON, WS_VEHICLE_WHEELSET};
static const int SPEC_VALS[] = {WS_SPEC_NONE, WS_SPEC_FRA1, WS_SPEC_FRA2, WS_SPEC_FRA3, WS_SPEC_FRA4, WS_SPEC_FRA5,
                                WS_SPEC_FRA6, WS_SPEC_GERMAN_LOW, WS_SPEC_GERMAN_HIGH, WS_SPEC_CN_TRUNK};
static const int CREEP_VALS[] = {0, 1, 2, 3}; /* ws_creep_method (creep.h): linear, she, fastsim, polach */

/* Asset entries: a rigid body part. */
#define BODY(p, m, what, maxm)                                                                     \
    {p ".mass", F_QTY, WS_DIM_MASS, 0, maxm, F_ASSET | F_GT, V(m.mass), 0, 0, 0, what " mass"},    \
    {p ".inertia.x", F_QTY, WS_DIM_INERTIA, 0, 1e8, F_ASSET | F_GT, V(m.inertia.x), 0, 0, 0,       \
     what " roll moment of inertia about its gravity centre"},                                      \
    {p ".inertia.y", F_QTY, WS_DIM_INERTIA, 0, 1e8, F_ASSET | F_GT, V(m.inertia.y), 0, 0, 0,       \
     what " pitch moment of inertia"},                                                              \
    {p ".inertia.z", F_QTY, WS_DIM_INERTIA, 0, 1e8, F_ASSET | F_GT, V(m.inertia.z), 0, 0, 0,       \
     what " yaw moment of inertia"},                                                                \
    {p ".cg_height", F_QTY, L, 0, 5, F_ASSET | F_GT, V(m.cg_height), 0, 0, 0,                      \
     what " gravity centre height above top of rail"}

#define BODYW(p, m, what, maxm)                                                                    \
    {p ".mass", F_QTY, WS_DIM_MASS, 0, maxm, F_ASSET | F_GT | F_WS, V(m.mass), 0, 0, 0, what " mass"},   \
    {p ".inertia.x", F_QTY, WS_DIM_INERTIA, 0, 1e8, F_ASSET | F_GT | F_WS, V(m.inertia.x), 0, 0, 0,      \
     what " roll moment of inertia about its gravity centre"},                                      \
    {p ".inertia.y", F_QTY, WS_DIM_INERTIA, 0, 1e8, F_ASSET | F_GT | F_WS, V(m.inertia.y), 0, 0, 0,      \
     what " pitch moment of inertia"},                                                              \
    {p ".inertia.z", F_QTY, WS_DIM_INERTIA, 0, 1e8, F_ASSET | F_GT | F_WS, V(m.inertia.z), 0, 0, 0,      \
     what " yaw moment of inertia"},                                                                \
    {p ".cg_height", F_QTY, L, 0, 5, F_ASSET | F_GT | F_WS, V(m.cg_height), 0, 0, 0,                     \
     what " gravity centre height above top of rail"}
#define AQW(k, d, lo, hi, m, doc) {k, F_QTY, d, lo, hi, F_ASSET | F_GT | F_WS, V(m), 0, 0, 0, doc}
#define AQ(k, d, lo, hi, m, doc) {k, F_QTY, d, lo, hi, F_ASSET, V(m), 0, 0, 0, doc}
#define AQP(k, d, lo, hi, m, doc) {k, F_QTY, d, lo, hi, F_ASSET | F_GT, V(m), 0, 0, 0, doc}

static const field FIELDS[] = {
    {"vehicle", F_STR, {0}, 0, 0, 0, V(name), 0, 0, "c70h", "vehicle asset (name in assets/vehicles/ or a .yaml path)"},
    {"speed", F_QTY, WS_DIM_VELOCITY, 0, 100, 0, S(speed), 0, 0, "19m/s", "running speed"},
    {"load.mass", F_QTY, WS_DIM_MASS, 0, 200e3, 0, S(load_mass), 0, 0, "70t", "cargo mass"},
    {"load.cg.x", F_QTY, L, -10, 10, 0, S(load_cg_x), 0, 0, "0m",
     "cargo gravity centre, longitudinal offset from the carbody centre, + towards bogie 1"},
    {"load.cg.y", F_QTY, L, -2, 2, 0, S(load_cg_y), 0, 0, "0m",
     "cargo gravity centre, lateral offset, + to the left in the direction of travel"},
    {"load.cg.z", F_QTY, L, 0, 6, F_GT, S(load_cg_z), 0, 0, "2.0m",
     "cargo gravity centre height above top of rail"},
    {"load.size.length", F_QTY, L, 0, 30, F_GT, S(load_length), 0, 0, "13m", "cargo block length (inertia)"},
    {"load.size.width", F_QTY, L, 0, 4, F_GT, S(load_width), 0, 0, "2.89m", "cargo block width (inertia)"},
    {"load.size.height", F_QTY, L, 0, 4, F_GT, S(load_height), 0, 0, "1.8m", "cargo block height (inertia)"},

    {"track.radius", F_QTY, L, 100, BIG, F_INF, S(radius), 0, 0, "inf",
     "circular curve radius (inf = tangent track; at least 100 m)"},
    {"track.cant", F_CANT, {0}, -0.2, 0.2, 0, S(cant), 0, 0, "0mm",
     "superelevation: a height over track.cant_base, or an angle"},
    {"track.cant_base", F_QTY, L, 1, 2, 0, S(cant_base), 0, 0, "1500mm", "base of a cant height (sin a = h/base)"},
    {"track.direction", F_ENUM, {0}, 0, 0, 0, S(direction), "left|right", DIR_VALS, "right",
     "the way the curve turns"},
    {"track.gauge", F_QTY, L, 1.0, 1.7, 0, S(gauge), 0, 0, "1435mm", "track gauge"},
    {"track.rail", F_STR, {0}, 0, 0, 0, S(rail_profile), 0, 0, "uic60", "rail profile (name in assets/profiles/ or a file)"},
    {"track.rail_ky", F_QTY, WS_DIM_STIFFNESS, 1e6, 1e10, F_INF, S(rail_ky), 0, 0, "inf",
     "lateral stiffness of each rail under one wheel (inf = rigid rails; on irregular track the default is 32 MN/m: docs/track.md)"},
    {"track.rail_cy", F_QTY, WS_DIM_DAMPING, 0, 1e8, 0, S(rail_cy), 0, 0, "80kN*s/m",
     "lateral damping of each rail under one wheel, parallel to rail_ky (docs/track.md)"},
    {"track.inclination", F_QTY, WS_DIM_ANGLE, 0, 0.1, 0, S(inclination), 0, 0, "1/40",
     "rail inclination towards the track centre (a slope such as 1/40 is an angle in rad)"},
    {"track.tangent", F_QTY, L, 0, 1e5, 0, S(tangent_length), 0, 0, "50m", "shorthand track: tangent length before the curve"},
    {"track.transition", F_QTY, L, 0, 1e4, 0, S(transition_length), 0, 0, "80m", "shorthand track: transition length"},
    {"track.curve", F_QTY, L, 0, 1e5, 0, S(curve_length), 0, 0, "250m", "shorthand track: circular curve length"},
    {"track.sections", F_SEQ, {0}, 0, WS_MAX_SECTIONS, 0, S(sections), 0, 0, 0,
     "explicit section list (replaces the shorthand)"},
    {"track.sections[].type", F_ENUM, {0}, 0, 0, 0, E(kind), "tangent|transition|curve", SEC_VALS, "tangent", "section type"},
    {"track.sections[].length", F_QTY, L, 0, 1e5, F_GT, E(length), 0, 0, "100m", "section length"},
    {"track.sections[].radius", F_QTY, L, 100, BIG, F_INF, E(radius), 0, 0, "inf", "radius at the section end"},
    {"track.sections[].cant", F_CANT, {0}, -0.2, 0.2, 0, E(cant), 0, 0, "0mm", "cant at the section end"},
    {"track.sections[].direction", F_ENUM, {0}, 0, 0, 0, E(direction), "left|right", DIR_VALS, "right", "turn direction"},

    {"track.irregularity.spectrum", F_ENUM, {0}, 0, 0, 0, S(irr_spectrum),
     "none|fra-1|fra-2|fra-3|fra-4|fra-5|fra-6|german-low|german-high|cn-trunk", SPEC_VALS, "none",
     "track irregularity synthesised from a published spectrum (docs/track.md); none = design track"},
    {"track.irregularity.seed", F_QTY, WS_DIM_NONE, 0, 9007199254740992.0, 0, S(irr_seed), 0, 0, "1",
     "realisation of the synthesised irregularity (an integer; a sweep axis)"},
    {"track.irregularity.wavelength.min", F_QTY, L, 1, 1000, 0, S(irr_lmin), 0, 0, "2m", "shortest synthesised wavelength"},
    {"track.irregularity.wavelength.max", F_QTY, L, 1, 1000, 0, S(irr_lmax), 0, 0, "100m", "longest synthesised wavelength"},
    {"track.irregularity.scale", F_QTY, WS_DIM_NONE, 0, 10, 0, S(irr_scale), 0, 0, "1",
     "multiplies the irregularity's amplitudes (a sweep axis)"},
    {"track.irregularity.file", F_STR, {0}, 0, 0, 0, S(irr_file), 0, 0, 0,
     "measured track geometry CSV instead of a spectrum (docs/track.md; relative to the scenario)"},

    {"contact.creep", F_ENUM, {0}, 0, 0, 0, S(creep), "linear|she|fastsim|polach", CREEP_VALS, "polach",
     "creep force law"},
    {"contact.mu", F_QTY, WS_DIM_NONE, 0, 1.5, 0, S(mu), 0, 0, "0.3", "wheel-rail friction coefficient"},
    {"contact.G", F_QTY, WS_DIM_PRESSURE, 1e9, 1e12, 0, S(shear_modulus), 0, 0, "82GPa", "shear modulus of wheel and rail steel"},
    {"contact.nu", F_QTY, WS_DIM_NONE, 0, 0.5, 0, S(poisson), 0, 0, "0.28", "Poisson's ratio of wheel and rail steel"},

    {"run.dt", F_QTY, WS_DIM_TIME, 1e-6, 0.01, 0, S(dt), 0, 0, "2ms", "integration time step (the vehicle sets a stability limit: 2.4 ms for the C70H)"},
    {"run.duration", F_QTY, WS_DIM_TIME, 0, 1e5, 0, S(duration), 0, 0, "0s", "simulated time (0 = to the end of the track)"},
    {"run.rate", F_QTY, WS_DIM_FREQUENCY, 1, 1e4, 0, S(rate), 0, 0, "100Hz", "output sample rate"},
    {"run.y0", F_QTY, L, -0.02, 0.02, 0, S(y0), 0, 0, "0mm", "initial lateral offset of the wheelsets, + left"},
    {"run.settle", F_QTY, WS_DIM_TIME, 0, 10, 0, S(settle), 0, 0, "3s", "longest settling before the clock starts, wedges as dampers, until at rest (0 = released at the nominal pose; at most the first section's length)"},

    {"vehicle.kind", F_ENUM, {0}, 0, 0, 0, V(kind), "wagon|wheelset", KIND_VALS, "wagon",
     "what the asset describes: a whole wagon, or one wheelset under a vertical axle load (validation)"},
    {"vehicle.wheelset.load", F_QTY, WS_DIM_FORCE, 0, 1e6, 0, V(axle_load), 0, 0, "0N",
     "vertical load on the axle of a single-wheelset asset"},
    BODY("vehicle.carbody", carbody, "tare carbody", 100e3),
    AQP("vehicle.carbody.inside_length", L, 1, 30, body_length, "inside length of the body"),
    AQP("vehicle.carbody.inside_width", L, 1, 4, body_width, "inside width of the body"),
    AQP("vehicle.carbody.inside_height", L, 0.3, 4, body_height, "inside height of the body"),
    AQP("vehicle.carbody.floor_height", L, 0.2, 3, floor_height, "floor height above top of rail"),
    {"vehicle.carbody.torsion_k", F_QTY, WS_DIM_ROTSTIFF, 1e5, BIG, F_ASSET | F_INF, V(torsion_k), 0, 0, 0,
     "carbody torsional stiffness about its longitudinal axis (inf: rigid)"},
    AQP("vehicle.bogie.centre_distance", L, 2, 30, centre_distance, "distance between bogie pivot centres 2l"),
    AQP("vehicle.bogie.wheelbase", L, 1, 4, wheelbase, "bogie wheelbase"),
    BODY("vehicle.bogie.bolster", bolster, "bolster", 5e3),
    BODY("vehicle.bogie.side_frame", side_frame, "side frame", 5e3),
    AQP("vehicle.bogie.side_frame_spacing", L, 1, 3, side_frame_spacing, "lateral distance between side frame centres"),
    BODYW("vehicle.wheelset", wheelset, "wheelset", 5e3),
    AQW("vehicle.wheelset.radius", L, 0.2, 0.7, wheel_radius, "nominal rolling radius r0"),
    AQW("vehicle.wheelset.contact_distance", L, 1, 2, contact_distance, "distance between nominal contact points 2d"),
    AQW("vehicle.wheelset.back_to_back", L, 1, 1.7, back_to_back, "wheel back-to-back distance"),
    {"vehicle.wheelset.profile", F_STR, {0}, 0, 0, F_ASSET | F_WS, V(wheel_profile), 0, 0, 0, "wheel profile"},
    AQP("vehicle.suspension.spring_nest.kz", WS_DIM_STIFFNESS, 0, 1e9, spring_kz, "spring nest vertical stiffness per side"),
    AQP("vehicle.suspension.spring_nest.ky", WS_DIM_STIFFNESS, 0, 1e9, spring_ky, "spring nest lateral stiffness per side"),
    AQP("vehicle.suspension.spring_nest.kx", WS_DIM_STIFFNESS, 0, 1e9, spring_kx, "spring nest longitudinal stiffness per side"),
    AQP("vehicle.suspension.spring_nest.height", L, 0.1, 1.5, spring_height, "height of the spring nest's mid-point above top of rail"),
    AQP("vehicle.suspension.spring_nest.travel", L, 0.005, 0.3, spring_travel, "load springs' compression from free height to solid"),
    AQP("vehicle.suspension.spring_nest.bolster_travel", L, 0.005, 0.3, bolster_travel,
        "bolster travel from the load springs' free height until it bottoms on the side frame"),
    AQP("vehicle.suspension.wedge.angle", WS_DIM_ANGLE, 0, 1.5, wedge_angle, "friction wedge angle"),
    AQ("vehicle.suspension.wedge.mu", WS_DIM_NONE, 0, 1.5, wedge_mu, "friction wedge friction coefficient"),
    AQP("vehicle.suspension.wedge.kz", WS_DIM_STIFFNESS, 0, 1e9, wedge_kz, "wedge spring vertical stiffness per wedge"),
    AQ("vehicle.suspension.wedge.preload", WS_DIM_FORCE, 0, 1e6, wedge_preload, "wedge spring force in tare position per wedge"),
    AQ("vehicle.suspension.wedge.head_start", L, 0, 0.1, wedge_head_start, "how much taller the wedge springs stand than the load springs"),
    AQP("vehicle.suspension.wedge.travel", L, 0.005, 0.3, wedge_travel, "wedge springs' compression from free height to solid"),
    AQP("vehicle.suspension.centre_plate.radius", L, 0.05, 0.5, centre_plate_radius, "centre plate radius"),
    AQ("vehicle.suspension.centre_plate.mu", WS_DIM_NONE, 0, 1.5, centre_plate_mu, "centre plate friction coefficient"),
    AQP("vehicle.suspension.centre_plate.height", L, 0.3, 2, centre_plate_height, "centre plate height above top of rail"),
    AQ("vehicle.suspension.centre_plate.k", WS_DIM_STIFFNESS, 1e7, 1e12, centre_plate_k, "vertical contact stiffness of the centre plate on its liner"),
    AQP("vehicle.suspension.side_bearer.spacing", L, 0.5, 3, side_bearer_spacing, "lateral distance between side bearers"),
    AQP("vehicle.suspension.side_bearer.k", WS_DIM_STIFFNESS, 0, 1e9, side_bearer_k, "side bearer vertical stiffness each"),
    AQ("vehicle.suspension.side_bearer.preload", WS_DIM_FORCE, 0, 1e6, side_bearer_preload, "side bearer preload each"),
    AQ("vehicle.suspension.side_bearer.mu", WS_DIM_NONE, 0, 1.5, side_bearer_mu, "side bearer friction coefficient"),
    AQP("vehicle.suspension.side_bearer.travel", L, 0, 0.1, side_bearer_travel, "side bearer's elastic travel from set-up height to solid"),
    AQP("vehicle.suspension.adapter.kx", WS_DIM_STIFFNESS, 0, 1e10, pad_kx, "adapter pad longitudinal stiffness per axle box"),
    AQP("vehicle.suspension.adapter.ky", WS_DIM_STIFFNESS, 0, 1e10, pad_ky, "adapter pad lateral stiffness per axle box"),
    AQP("vehicle.suspension.adapter.kz", WS_DIM_STIFFNESS, 0, 1e10, pad_kz, "adapter pad vertical stiffness per axle box"),
    AQP("vehicle.suspension.adapter.width", L, 0.02, 0.5, pad_width, "lateral width of the adapter seat (its two vertical support points)"),
    AQ("vehicle.suspension.adapter.clearance_x", L, 0, 0.05, pad_clearance_x, "adapter longitudinal clearance"),
    AQ("vehicle.suspension.adapter.clearance_y", L, 0, 0.05, pad_clearance_y, "adapter lateral clearance"),
    AQ("vehicle.suspension.gib_clearance", L, 0, 0.1, gib_clearance, "bolster gib lateral clearance"),
    AQ("vehicle.suspension.cross_brace_k", WS_DIM_STIFFNESS, 0, 1e10, cross_brace_k, "cross-bracing warp stiffness"),
    {"vehicle.service.max_speed", F_QTY, WS_DIM_VELOCITY, 0, 200, 0, V(max_speed), 0, 0, "0m/s",
     "largest service speed (0: not known); above it commands warn"},
    {"vehicle.service.capacity", F_QTY, WS_DIM_MASS, 0, 1e6, 0, V(capacity), 0, 0, "0kg",
     "load capacity (0: not known); a heavier load makes commands warn"},
    {"vehicle.service.cg_height_limit", F_QTY, L, 0, 10, 0, V(cg_height_limit), 0, 0, "0m",
     "loading rules' limit on the loaded wagon's gravity-centre height above rail (0: not known)"},
};
#define NFIELDS ((int)(sizeof FIELDS / sizeof FIELDS[0]))
_Static_assert(sizeof FIELDS / sizeof FIELDS[0] <= WS_MAX_FIELDS, "raise WS_MAX_FIELDS");

static int is_elem(const field *f) { return strstr(f->key, "[]") != NULL; }

static const field *find_field(const char *key) {
    for (int i = 0; i < NFIELDS; i++)
        if (strcmp(FIELDS[i].key, key) == 0) return &FIELDS[i];
    return NULL;
}

/* Nonzero when some field lies below prefix (prefix + "." or prefix + "[]"). */
static int is_prefix(const char *prefix) {
    size_t n = strlen(prefix);
    for (int i = 0; i < NFIELDS; i++)
        if (strncmp(FIELDS[i].key, prefix, n) == 0 && FIELDS[i].key[n] == '.') return 1;
    return 0;
}

static size_t edit_distance(const char *a, const char *b) {
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63) return 99;
    size_t d[64][64];
    for (size_t i = 0; i <= la; i++) d[i][0] = i;
    for (size_t j = 0; j <= lb; j++) d[0][j] = j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            size_t c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < c) c = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < c) c = d[i][j - 1] + 1;
            d[i][j] = c;
        }
    return d[la][lb];
}

/* A "did you mean" hint for an unknown key, or "". */
static void suggest(const char *key, char *buf, size_t n) {
    size_t best = 4;
    const char *who = NULL;
    for (int i = 0; i < NFIELDS; i++)
        if (strcmp(key, FIELDS[i].key) == 0) { /* the key itself, in the wrong form: no "did you mean" itself */
            if (FIELDS[i].kind == F_SEQ) snprintf(buf, n, " (%s is a list: give its items' keys, e.g. --set %s.0.length=50m)", key, key);
            else snprintf(buf, n, " (%s takes a single value)", key);
            return;
        }
    for (int i = 0; i < NFIELDS; i++) {
        size_t dd = edit_distance(key, FIELDS[i].key);
        if (dd < best) { best = dd; who = FIELDS[i].key; }
    }
    if (who) snprintf(buf, n, " (did you mean '%s'?)", who);
    else snprintf(buf, n, " (wagonsim show lists every key)");
}

static void *field_ptr(ws_scenario *s, const field *f, int elem) {
    if (is_elem(f)) return (char *)&s->sections[elem] + f->off;
    return (char *)s + f->off;
}

static int field_index(const field *f) { return (int)(f - FIELDS); }

static void fmt_range(const field *f, char *buf, size_t n) {
    const char *u = ws_dim_si_unit(f->dim);
    if (f->hi >= BIG)
        snprintf(buf, n, "%s %g %s%s", (f->flags & F_GT) ? ">" : ">=", f->lo, u,
                 (f->flags & F_INF) ? " or inf" : "");
    else if (f->flags & F_GT) /* an exclusive lower bound: "0 m to 6 m" read as if 0 were allowed */
        snprintf(buf, n, "> %g %s and <= %g %s", f->lo, u, f->hi, u);
    else
        snprintf(buf, n, "%g %s to %g %s", f->lo, u, f->hi, u);
}

/* Parses text into the field. msg receives the reason on failure. */
static int parse_value(ws_scenario *s, const field *f, int elem, const char *text, char *msg,
                       size_t n) {
    void *p = field_ptr(s, f, elem);
    switch (f->kind) {
    case F_STR:
        if (!text[0]) { snprintf(msg, n, "empty name"); return -1; }
        if (strlen(text) >= WS_NAME_MAX) { snprintf(msg, n, "name longer than %d bytes", WS_NAME_MAX - 1); return -1; }
        snprintf((char *)p, WS_NAME_MAX, "%s", text);
        return 0;
    case F_ENUM: {
        const char *c = f->choices;
        for (int i = 0; *c; i++) {
            const char *bar = strchr(c, '|');
            size_t len = bar ? (size_t)(bar - c) : strlen(c);
            if (strlen(text) == len && strncmp(text, c, len) == 0) {
                *(int *)p = f->enum_vals[i];
                return 0;
            }
            if (!bar) break;
            c = bar + 1;
        }
        snprintf(msg, n, "'%s' is not one of %s", text, f->choices);
        return -1;
    }
    case F_QTY:
    case F_CANT: {
        double v;
        char e[384];
        if (f->kind == F_QTY) {
            if (ws_quantity_parse(text, f->dim, &v, e, sizeof e) != 0) { snprintf(msg, n, "%s", e); return -1; }
        } else {
            /* A cant height over the base, or an angle. */
            const ws_dim dims[2] = {WS_DIM_LENGTH, WS_DIM_ANGLE};
            int which = 0;
            if (ws_quantity_parse_any(text, dims, 2, &which, &v, e, sizeof e) != 0) { snprintf(msg, n, "%s", e); return -1; }
            if (which == 0) {
                double base = s->cant_base > 0 ? s->cant_base : 1.5;
                if (fabs(v) > 0.25 * base) {
                    snprintf(msg, n, "cant height %g m is more than a quarter of the base %g m", v, base);
                    return -1;
                }
                v = asin(v / base);
            }
        }
        if (isinf(v)) {
            if (!(f->flags & F_INF) || v < 0) { snprintf(msg, n, "'%s': infinite value not allowed here", text); return -1; }
        } else {
            char r[128];
            int below = (f->flags & F_GT) ? !(v > f->lo) : !(v >= f->lo);
            if (below || v > f->hi) {
                fmt_range(f, r, sizeof r);
                snprintf(msg, n, "'%s' is out of range: allowed %s", text, r);
                return -1;
            }
        }
        *(double *)p = v;
        return 0;
    }
    default:
        snprintf(msg, n, "internal: not a scalar key");
        return -1;
    }
}

/* ----------------------------------------------------------------------------------------------
 * YAML walking */

typedef struct walk {
    ws_scenario *s;
    const char *file;
    const char *only_prefix; /* when set, keys must start with it (asset files) */
    const char *root;        /* prefix added to every key (asset files: "vehicle") */
    int skip_vehicle_name;   /* ignore the "vehicle" scalar (already resolved) */
    unsigned char seen[WS_MAX_FIELDS];
    struct fy_node *key;     /* the key being read: the position of a value that has none (`speed:`) */
    ws_error *err;
} walk;

/* The position of a node: its own token for scalars, the first key or item for collections
 * (libfyaml 0.7 keeps tokens only for scalars). */
static const struct fy_mark *node_mark(struct fy_node *n) {
    for (int depth = 0; n && depth < 64; depth++) {
        switch (fy_node_get_type(n)) {
        case FYNT_SCALAR: {
            struct fy_token *t = fy_node_get_scalar_token(n);
            return t ? fy_token_start_mark(t) : NULL;
        }
        case FYNT_MAPPING: {
            void *it = NULL;
            struct fy_node_pair *pr = fy_node_mapping_iterate(n, &it);
            n = pr ? fy_node_pair_key(pr) : NULL;
            break;
        }
        case FYNT_SEQUENCE: {
            void *it = NULL;
            n = fy_node_sequence_iterate(n, &it);
            break;
        }
        default: return NULL;
        }
    }
    return NULL;
}

static int at_node(walk *w, struct fy_node *n, int code, const char *fmt, const char *a, const char *b) {
    const struct fy_mark *m = n ? node_mark(n) : NULL;
    if (!m && w->key) m = node_mark(w->key);
    char what[768];
    snprintf(what, sizeof what, fmt, a, b);
    if (m)
        return ws_error_set(w->err, code, "%s:%d:%d: %s", w->file, m->line + 1, m->column + 1, what);
    return ws_error_set(w->err, code, "%s: %s", w->file, what);
}

static void node_origin(walk *w, struct fy_node *n, char *buf, size_t len) {
    const struct fy_mark *m = node_mark(n);
    if (m) snprintf(buf, len, "%s:%d:%d", w->file, m->line + 1, m->column + 1);
    else snprintf(buf, len, "%s", w->file);
}

static int walk_node(walk *w, struct fy_node *n, const char *path, int elem, struct fy_node *key);

static int walk_scalar(walk *w, struct fy_node *n, const char *path, int elem) {
    const field *f = find_field(path);
    if (!f || f->kind == F_SEQ) {
        char hint[160];
        suggest(path, hint, sizeof hint);
        return at_node(w, n, WS_EINPUT, "unknown key '%s'%s", path, hint);
    }
    size_t len;
    const char *t = fy_node_get_scalar(n, &len);
    char text[512];
    if (!t || len >= sizeof text) return at_node(w, n, WS_EINPUT, "value of '%s' too long%s", path, "");
    memcpy(text, t, len);
    text[len] = 0;
    char msg[512];
    if (parse_value(w->s, f, elem, text, msg, sizeof msg) != 0)
        return at_node(w, n, WS_EINPUT, "%s: %s", path, msg);
    if (!is_elem(f)) {
        node_origin(w, n, w->s->origin[field_index(f)], sizeof w->s->origin[0]);
        w->seen[field_index(f)] = 1;
    }
    return WS_OK;
}

static void section_defaults(ws_scenario *s, int i);

/* n is the value; key (may be NULL) the key node it stands under, where errors about the key point. */
static int walk_node(walk *w, struct fy_node *n, const char *path, int elem, struct fy_node *key) {
    struct fy_node *at = key ? key : n;
    switch (fy_node_get_type(n)) {
    case FYNT_SCALAR:
        if (!path[0]) return at_node(w, n, WS_EINPUT, "expected a mapping of keys%s%s", "", "");
        if (w->skip_vehicle_name && strcmp(path, "vehicle") == 0) return WS_OK;
        return walk_scalar(w, n, path, elem);
    case FYNT_MAPPING: {
        void *it = NULL;
        struct fy_node_pair *pr;
        if (path[0] && !is_prefix(path)) {
            const field *f = find_field(path);
            if (f) return at_node(w, at, WS_EINPUT, "'%s' takes a single value, not a mapping%s", path, "");
            char hint[160];
            suggest(path, hint, sizeof hint);
            return at_node(w, at, WS_EINPUT, "unknown key '%s'%s", path, hint);
        }
        while ((pr = fy_node_mapping_iterate(n, &it)) != NULL) {
            struct fy_node *k = fy_node_pair_key(pr), *v = fy_node_pair_value(pr);
            if (!k || fy_node_get_type(k) != FYNT_SCALAR)
                return at_node(w, k ? k : n, WS_EINPUT, "keys must be plain names%s%s", "", "");
            size_t kl;
            const char *kt = fy_node_get_scalar(k, &kl);
            char sub[256];
            if (!path[0] && w->root) snprintf(sub, sizeof sub, "%s.%.*s", w->root, (int)kl, kt);
            else if (!path[0]) snprintf(sub, sizeof sub, "%.*s", (int)kl, kt);
            else snprintf(sub, sizeof sub, "%s.%.*s", path, (int)kl, kt);
            /* vehicle: {asset: name, ...overrides} */
            if (strcmp(sub, "vehicle.asset") == 0) {
                if (w->skip_vehicle_name) continue;
                snprintf(sub, sizeof sub, "vehicle");
            }
            if (w->only_prefix && strncmp(sub, w->only_prefix, strlen(w->only_prefix)) != 0)
                continue;
            if (!v) return at_node(w, k, WS_EINPUT, "'%s' has no value%s", sub, "");
            if (!find_field(sub) && !is_prefix(sub)) {
                char hint[160];
                suggest(sub, hint, sizeof hint);
                return at_node(w, k, WS_EINPUT, "unknown key '%s'%s", sub, hint);
            }
            if (fy_node_get_type(v) == FYNT_SCALAR && !find_field(sub) && is_prefix(sub) &&
                !(strcmp(sub, "vehicle") == 0)) {
                return at_node(w, v, WS_EINPUT, "'%s' is a group of keys, not a single value%s", sub, "");
            }
            w->key = k;
            int rc = walk_node(w, v, sub, elem, k);
            if (rc) return rc;
        }
        return WS_OK;
    }
    case FYNT_SEQUENCE: {
        const field *f = find_field(path);
        if (!f || f->kind != F_SEQ)
            return at_node(w, at, WS_EINPUT, "'%s' does not take a list%s", path, "");
        int count = fy_node_sequence_item_count(n);
        if (count > WS_MAX_SECTIONS)
            return at_node(w, n, WS_EINPUT, "'%s': too many sections (at most %s)", path, WS_STR(WS_MAX_SECTIONS));
        if (count == 0) /* was read as no list at all: the shorthand's track, silently */
            return at_node(w, n, WS_EINPUT, "'%s': an empty list (give the sections, or leave the key out for the shorthand)%s", path, "");
        char sub[256];
        snprintf(sub, sizeof sub, "%s[]", path);
        void *it = NULL;
        struct fy_node *item;
        int i = 0;
        w->s->nsections = 0;
        while ((item = fy_node_sequence_iterate(n, &it)) != NULL) {
            if (fy_node_get_type(item) != FYNT_MAPPING)
                return at_node(w, item, WS_EINPUT, "each entry of '%s' is a mapping (type, length, ...)%s", path, "");
            section_defaults(w->s, i);
            w->s->nsections = i + 1;
            int rc = walk_node(w, item, sub, i, NULL);
            if (rc) return rc;
            i++;
        }
        node_origin(w, n, w->s->origin[field_index(f)], sizeof w->s->origin[0]);
        return WS_OK;
    }
    default:
        return at_node(w, n, WS_EINPUT, "unsupported YAML node%s%s", "", "");
    }
}

/* ----------------------------------------------------------------------------------------------
 * defaults, overrides, validation */

static void section_defaults(ws_scenario *s, int i) {
    for (int k = 0; k < NFIELDS; k++) {
        const field *f = &FIELDS[k];
        if (!is_elem(f) || !f->def) continue;
        char msg[256];
        if (parse_value(s, f, i, f->def, msg, sizeof msg) != 0) abort(); /* a bad built-in default */
    }
    s->sections[i].direction = s->direction;
}

static void apply_defaults(ws_scenario *s) {
    for (int k = 0; k < NFIELDS; k++) {
        const field *f = &FIELDS[k];
        if (is_elem(f) || f->kind == F_SEQ || !f->def) continue;
        char msg[256];
        /* cant_base must precede cant (the table order ensures it for defaults of 0). */
        if (parse_value(s, f, 0, f->def, msg, sizeof msg) != 0) abort();
        snprintf(s->origin[k], sizeof s->origin[0], "default");
    }
}

int ws_scenario_steady_turn(const ws_scenario *s) {
    if (s->nsections == 0) return isinf(s->radius) ? 0 : s->direction;
    int best = -1;
    for (int i = 0; i < s->nsections; i++)
        if (s->sections[i].kind == WS_SEC_CURVE && s->sections[i].length > 0 && (best < 0 || s->sections[i].length > s->sections[best].length))
            best = i;
    return best < 0 || isinf(s->sections[best].radius) ? 0 : s->sections[best].direction;
}

const char *ws_asset_dir(void) {
    const char *e = getenv("WAGONSIM_ASSETS");
    if (e && e[0]) return e;
#ifdef WS_ASSET_DIR
    return WS_ASSET_DIR;
#else
    return "assets";
#endif
}

/* Resolves the vehicle asset path: a name in assets/vehicles/, or a path relative to the scenario. */
static void vehicle_path(const ws_scenario *s, char *buf, size_t n) {
    const char *v = s->vehicle.name;
    size_t len = strlen(v);
    if (strchr(v, '/') || (len > 5 && strcmp(v + len - 5, ".yaml") == 0)) {
        if (v[0] == '/' || !s->file[0]) { snprintf(buf, n, "%s", v); return; }
        const char *slash = strrchr(s->file, '/');
        if (!slash) { snprintf(buf, n, "%s", v); return; }
        snprintf(buf, n, "%.*s/%s", (int)(slash - s->file), s->file, v);
        return;
    }
    snprintf(buf, n, "%s/vehicles/%s.yaml", ws_asset_dir(), v);
}

static int load_vehicle(ws_scenario *s, ws_error *err) {
    char path[2 * WS_NAME_MAX + 32];
    vehicle_path(s, path, sizeof path);
    char *buf;
    struct fy_document *doc = ws_yaml_load(path, NULL, 0, WS_YAML_MAX_BYTES, NULL, &buf, err);
    if (!doc) return err->code;
    walk w = {.s = s, .file = path, .root = "vehicle", .err = err, .skip_vehicle_name = 1};
    struct fy_node *root = fy_document_root(doc);
    int rc = root ? walk_node(&w, root, "", 0, NULL) : ws_error_set(err, WS_EINPUT, "%s: empty asset file", path);
    ws_yaml_free(doc, buf);
    if (rc) return rc;
    int single = s->vehicle.kind == WS_VEHICLE_WHEELSET;
    for (int k = 0; k < NFIELDS; k++)
        if ((FIELDS[k].flags & F_ASSET) && !w.seen[k] && (!single || (FIELDS[k].flags & F_WS)))
            return ws_error_set(err, WS_EINPUT, "%s: missing key '%s' (%s)", path, FIELDS[k].key + 8, FIELDS[k].doc);
    snprintf(s->vehicle.file, sizeof s->vehicle.file, "%s", path);
    return WS_OK;
}

/* Checks between keys; origin names the key that is wrong. */
static int validate(ws_scenario *s, ws_error *err) {
    const ws_vehicle *v = &s->vehicle;
#define WHERE(key) (s->origin[field_index(find_field(key))])
    if (v->kind == WS_VEHICLE_WHEELSET) {
        if (!(v->axle_load > 0))
            return ws_error_set(err, WS_EINPUT, "%s: a single-wheelset asset needs vehicle.wheelset.load > 0 N", WHERE("vehicle.wheelset.load"));
        goto track_checks;
    }
    if (v->contact_distance >= v->side_frame_spacing * 2)
        return ws_error_set(err, WS_EINPUT, "%s: vehicle.wheelset.contact_distance %g m is implausible", WHERE("vehicle.wheelset.contact_distance"), v->contact_distance);
    if (v->wheelbase >= v->centre_distance)
        return ws_error_set(err, WS_EINPUT, "%s: vehicle.bogie.wheelbase %g m must be shorter than the bogie centre distance %g m", WHERE("vehicle.bogie.wheelbase"), v->wheelbase, v->centre_distance);
    if (s->load_mass > 0) {
        if (fabs(s->load_cg_x) > 0.5 * v->body_length)
            return ws_error_set(err, WS_EINPUT, "%s: load.cg.x = %g m puts the cargo outside the body (inside length %g m: |x| <= %g m)", WHERE("load.cg.x"), s->load_cg_x, v->body_length, 0.5 * v->body_length);
        if (fabs(s->load_cg_y) > 0.5 * v->body_width)
            return ws_error_set(err, WS_EINPUT, "%s: load.cg.y = %g m puts the cargo outside the body (inside width %g m: |y| <= %g m)", WHERE("load.cg.y"), s->load_cg_y, v->body_width, 0.5 * v->body_width);
        if (s->load_cg_z < v->floor_height)
            return ws_error_set(err, WS_EINPUT, "%s: load.cg.z = %g m is below the body floor (%g m above rail)", WHERE("load.cg.z"), s->load_cg_z, v->floor_height);
    }
track_checks:
    /* Defaults that follow the track: set when the track is or becomes irregular (a spectrum or a
       file, at any scale, so that a sweep over the scale keeps one model), kept when a later change
       (a sweep's axis) makes it regular again; a value the user gives is kept.
       - Rails: compliant (WS_RAIL_KY_IRREGULAR) on irregular track, where rigid rails stop most
         FRA-4/FRA-5 runs as a gauge pinch (4 of 5 seeds each): the rails' spread is what limits
         such a run. Rigid on design track, as every result before the option.
       - Step: 1 ms on irregular track, where at 2 ms the flange impacts diverge or climb
         numerically (FRA-4/FRA-5, 19 and 25 m/s, 5 seeds each: 9 of 15 runs failed at 2 ms,
         none at 1 ms), and on compliant rails, where at 2 ms the default curve's entry rings
         from step to step (wheel 2L's Q between 0.97 and 18.5 kN, its contact 4 mm to and fro)
         and at 1 ms far less (docs/track.md, "The step on compliant rails"). */
    {
        const int irregular = s->irr_spectrum != WS_SPEC_NONE || s->irr_file[0];
        char *ok = s->origin[field_index(find_field("track.rail_ky"))], *od = s->origin[field_index(find_field("run.dt"))];
        if (irregular && strncmp(ok, "default", 7) == 0) {
            s->rail_ky = WS_RAIL_KY_IRREGULAR;
            snprintf(ok, sizeof s->origin[0], "default on irregular track (rails that spread: docs/track.md)");
        }
        if ((irregular || !isinf(s->rail_ky)) && strncmp(od, "default", 7) == 0 && s->dt > 1e-3) {
            s->dt = 1e-3;
            snprintf(od, sizeof s->origin[0], "%s", irregular ? "default on irregular track (flange impacts need 1 ms: docs/track.md)"
                                                              : "default on compliant rails (2 ms rings: docs/track.md)");
        }
    }
    /* a sample per step at most: above the step rate samples would repeat, not resolve more */
    if (s->rate * s->dt > 1 + 1e-9)
        return ws_error_set(err, WS_EINPUT, "%s: run.rate %g Hz is above the step rate 1/run.dt = %g Hz", WHERE("run.rate"), s->rate, 1 / s->dt);
    if (s->nsections > 0 && !isinf(s->radius))
        return ws_error_set(err, WS_EINPUT, "%s: give either track.sections or the shorthand track.radius, not both", WHERE("track.sections"));
    if (isinf(s->radius) && s->cant != 0.0 && s->nsections == 0)
        return ws_error_set(err, WS_EINPUT, "%s: track.cant on tangent track (radius inf) must be 0", WHERE("track.cant"));
    if (s->irr_seed != floor(s->irr_seed))
        return ws_error_set(err, WS_EINPUT, "%s: track.irregularity.seed = %.17g must be an integer", WHERE("track.irregularity.seed"), s->irr_seed);
    if (!(s->irr_lmin < s->irr_lmax))
        return ws_error_set(err, WS_EINPUT, "%s: track.irregularity.wavelength.min = %g m must be below wavelength.max = %g m", WHERE("track.irregularity.wavelength.min"),
                            s->irr_lmin, s->irr_lmax);
    if (s->irr_file[0] && s->irr_spectrum != WS_SPEC_NONE)
        return ws_error_set(err, WS_EINPUT, "%s: give either track.irregularity.file or track.irregularity.spectrum, not both", WHERE("track.irregularity.file"));
#undef WHERE
    return WS_OK;
}

/* Splits "a.b.3.c" into the schema key "a.b[].c" and the index 3. */
static int set_key(const char *key, char *schema, size_t n, int *index) {
    *index = -1;
    size_t o = 0;
    const char *p = key;
    while (*p && o + 3 < n) {
        if (*p == '.' && isdigit((unsigned char)p[1])) {
            char *end;
            long i = strtol(p + 1, &end, 10);
            if (*end != '.' && *end != 0) return -1;
            if (*index >= 0 || i < 0 || i >= WS_MAX_SECTIONS) return -1;
            *index = (int)i;
            schema[o++] = '[';
            schema[o++] = ']';
            p = end;
            continue;
        }
        schema[o++] = *p++;
    }
    schema[o] = 0;
    return *p ? -1 : 0;
}

static int set_one(ws_scenario *s, const char *key, const char *value, const char *origin,
                   ws_error *err) {
    char skey[256];
    int idx;
    if (set_key(key, skey, sizeof skey, &idx) != 0)
        return ws_error_set(err, WS_EINPUT, "%s: bad key '%s'", origin, key);
    if (strcmp(skey, "vehicle.asset") == 0) snprintf(skey, sizeof skey, "vehicle");
    const field *f = find_field(skey);
    if (f && f->kind == F_SEQ)
        return ws_error_set(err, WS_EINPUT, "%s: %s is a list: set its items' keys, e.g. --set %s.0.length=50m", origin, key, key);
    if (!f) {
        char hint[160];
        suggest(skey, hint, sizeof hint);
        return ws_error_set(err, WS_EINPUT, "%s: unknown key '%s'%s", origin, key, hint);
    }
    if (is_elem(f)) {
        if (idx < 0 || idx > s->nsections)
            return ws_error_set(err, WS_EINPUT, "%s: section index must be 0..%d", origin, s->nsections);
        if (idx == s->nsections) {
            section_defaults(s, idx);
            s->nsections++;
        }
    }
    char msg[512];
    if (parse_value(s, f, idx < 0 ? 0 : idx, value, msg, sizeof msg) != 0)
        return ws_error_set(err, WS_EINPUT, "%s: %s: %s", origin, key, msg);
    if (!is_elem(f)) snprintf(s->origin[field_index(f)], sizeof s->origin[0], "%s", origin);
    return WS_OK;
}

int ws_scenario_set(ws_scenario *s, const char *key, const char *value, const char *origin,
                    ws_error *err) {
    /* the asset is read once, at load: setting its name here would change nothing else (a sweep
     * axis over vehicle gave identical rows) */
    if (strcmp(key, "vehicle") == 0 || strcmp(key, "vehicle.asset") == 0)
        return ws_error_set(err, WS_EINPUT, "%s: the vehicle asset is chosen when the scenario is loaded (--set vehicle=NAME); "
                                            "sweep each vehicle in its own -o DIR", origin);
    int rc = set_one(s, key, value, origin, err);
    if (rc) return rc;
    return validate(s, err);
}

/* Splits "key=value" from a --set. */
static int split_set(const char *arg, char *key, size_t kn, const char **value) {
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg || (size_t)(eq - arg) >= kn) return -1;
    memcpy(key, arg, (size_t)(eq - arg));
    key[eq - arg] = 0;
    *value = eq + 1;
    return 0;
}

static int load_any(const char *path, const char *text, size_t len, const char *const *sets,
                    int nsets, ws_scenario *out, ws_error *err) {
    ws_error dummy;
    if (!err) err = &dummy;
    err->code = WS_OK;
    err->msg[0] = 0;
    memset(out, 0, sizeof *out);
    snprintf(out->file, sizeof out->file, "%s", path);
    apply_defaults(out);

    char *buf;
    struct fy_document *doc = ws_yaml_load(path, text, len, WS_YAML_MAX_BYTES, NULL, &buf, err);
    if (!doc) return err->code;
    struct fy_node *root = fy_document_root(doc);
    if (!root || fy_node_get_type(root) != FYNT_MAPPING) {
        ws_yaml_free(doc, buf);
        return ws_error_set(err, WS_EINPUT, "%s:1:1: a scenario is a mapping of keys (vehicle, speed, load, track, ...)", path);
    }

    /* 1. Which vehicle: the file's `vehicle` (or vehicle.asset), then a --set of it. */
    walk w = {.s = out, .file = path, .only_prefix = "vehicle", .err = err};
    int rc = walk_node(&w, root, "", 0, NULL);
    /* walk_node with only_prefix also read vehicle.* overrides; they are read again after the
     * asset below, so that they win over it. */
    for (int i = 0; !rc && i < nsets; i++) {
        char key[256];
        const char *val;
        if (split_set(sets[i], key, sizeof key, &val) != 0) continue;
        if (strcmp(key, "vehicle") == 0 || strcmp(key, "vehicle.asset") == 0) {
            char o[300];
            snprintf(o, sizeof o, "--set %s", sets[i]);
            rc = set_one(out, key, val, o, err);
        }
    }
    /* 2. The asset, 3. the whole scenario file over it, 4. the --set overrides in order. */
    if (!rc) rc = load_vehicle(out, err);
    if (!rc) {
        walk w2 = {.s = out, .file = path, .skip_vehicle_name = 1, .err = err};
        /* cant heights depend on cant_base: read cant_base first when the file gives it. */
        struct fy_node *cb = fy_node_by_path(root, "/track/cant_base", (size_t)-1, FYNWF_DONT_FOLLOW);
        if (cb && fy_node_get_type(cb) == FYNT_SCALAR) rc = walk_scalar(&w2, cb, "track.cant_base", 0);
        if (!rc) rc = walk_node(&w2, root, "", 0, NULL);
    }
    ws_yaml_free(doc, buf);
    for (int i = 0; !rc && i < nsets; i++) {
        char key[256];
        const char *val;
        char o[300];
        snprintf(o, sizeof o, "--set %s", sets[i]);
        if (split_set(sets[i], key, sizeof key, &val) != 0) {
            rc = ws_error_set(err, WS_EINPUT, "--set '%s': expected key=value", sets[i]);
            break;
        }
        if (strcmp(key, "vehicle") == 0 || strcmp(key, "vehicle.asset") == 0) continue;
        rc = set_one(out, key, val, o, err);
    }
    if (!rc) rc = validate(out, err);
    return rc;
}

int ws_scenario_load(const char *path, const char *const *sets, int nsets, ws_scenario *out,
                     ws_error *err) {
    return load_any(path, NULL, 0, sets, nsets, out, err);
}

int ws_scenario_load_buffer(const char *name, const char *text, size_t len, const char *const *sets,
                            int nsets, ws_scenario *out, ws_error *err) {
    return load_any(name, text ? text : "", text ? len : 0, sets, nsets, out, err);
}

int ws_scenario_get(const ws_scenario *s, const char *key, double *out, ws_error *err) {
    char skey[256];
    int idx;
    if (set_key(key, skey, sizeof skey, &idx) != 0)
        return ws_error_set(err, WS_EINPUT, "bad key '%s'", key);
    const field *f = find_field(skey);
    if (!f || (f->kind != F_QTY && f->kind != F_CANT && f->kind != F_ENUM))
        return ws_error_set(err, WS_EINPUT, "'%s' is not a numeric key", key);
    if (is_elem(f) && (idx < 0 || idx >= s->nsections))
        return ws_error_set(err, WS_EINPUT, "'%s': no such section", key);
    const void *p = field_ptr((ws_scenario *)s, f, idx < 0 ? 0 : idx);
    *out = f->kind == F_ENUM ? *(const int *)p : *(const double *)p;
    return WS_OK;
}

static void print_value(const ws_scenario *s, const field *f, int elem, FILE *fp, const char *key) {
    const void *p = field_ptr((ws_scenario *)s, f, elem);
    char val[WS_NAME_MAX + 32];
    switch (f->kind) {
    case F_STR: snprintf(val, sizeof val, "%s", (const char *)p); break;
    case F_ENUM: {
        int v = *(const int *)p, i = 0;
        const char *c = f->choices;
        snprintf(val, sizeof val, "?");
        while (c && *c) {
            const char *bar = strchr(c, '|');
            size_t len = bar ? (size_t)(bar - c) : strlen(c);
            if (f->enum_vals[i] == v) { snprintf(val, sizeof val, "%.*s", (int)len, c); break; }
            if (!bar) break;
            c = bar + 1;
            i++;
        }
        break;
    }
    case F_CANT: {
        double a = *(const double *)p;
        snprintf(val, sizeof val, "%.9g rad  (%.6g deg, tan %.6g, h = %.4g mm over %.4g m)", a, a * 180 / M_PI, tan(a), sin(a) * s->cant_base * 1e3, s->cant_base);
        break;
    }
    default: {
        double d = *(const double *)p;
        const char *u = ws_dim_si_unit(f->dim);
        if (isinf(d)) snprintf(val, sizeof val, "inf");
        else snprintf(val, sizeof val, "%.9g%s%s", d, u[0] ? " " : "", u);
    }
    }
    fprintf(fp, "%-44s %-30s", key, val);
}

void ws_scenario_print(const ws_scenario *s, FILE *fp) {
    fprintf(fp, "# scenario %s (vehicle asset %s)\n# key  value (SI)  # origin: what it is\n", s->file, s->vehicle.file);
    for (int k = 0; k < NFIELDS; k++) {
        const field *f = &FIELDS[k];
        if (is_elem(f)) continue;
        if (f->kind == F_SEQ) {
            fprintf(fp, "%-44s %-30d # %s: %s\n", f->key, s->nsections, s->nsections ? s->origin[k] : "default", f->doc);
            for (int i = 0; i < s->nsections; i++)
                for (int j = 0; j < NFIELDS; j++) {
                    const field *g = &FIELDS[j];
                    if (!is_elem(g)) continue;
                    char key[256];
                    const char *tail = strstr(g->key, "[]") + 2;
                    snprintf(key, sizeof key, "track.sections.%d%s", i, tail);
                    print_value(s, g, i, fp, key);
                    fprintf(fp, " # %s\n", g->doc);
                }
            continue;
        }
        print_value(s, f, 0, fp, f->key);
        fprintf(fp, " # %s: %s\n", s->origin[k][0] ? s->origin[k] : "default", f->doc);
    }
}
