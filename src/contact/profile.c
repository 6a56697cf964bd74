/* Profiles: readers (plain text, SIMPACK/CONTACT .prw/.prr), analytic shapes, GSL spline smoothing.
 * Conventions and file formats: include/wagonsim/profile.h. */
#include "wagonsim/profile.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "contact/profile_internal.h"
#include "core/text.h"
#include "wagonsim/scenario.h"

#define MAX_POINTS 200000

typedef struct pts {
    double *y, *z; /* m */
    int *line;     /* source line of each point */
    int n, cap;
} pts;

/* Appends a point: 0, -2 past MAX_POINTS (bad input), -1 out of memory. */
static int pts_push(pts *p, double y, double z, int line) {
    if (p->n >= MAX_POINTS) return -2;
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 1024;
        if (cap > MAX_POINTS) cap = MAX_POINTS;
        double *ny = realloc(p->y, (size_t)cap * sizeof *ny);
        if (!ny) return -1;
        p->y = ny;
        double *nz = realloc(p->z, (size_t)cap * sizeof *nz);
        if (!nz) return -1;
        p->z = nz;
        int *nl = realloc(p->line, (size_t)cap * sizeof *nl);
        if (!nl) return -1;
        p->line = nl;
        p->cap = cap;
    }
    p->y[p->n] = y;
    p->z[p->n] = z;
    p->line[p->n] = line;
    p->n++;
    return 0;
}

static int too_many(int prc, const char *path, int line, ws_error *err) {
    if (prc == -2) return ws_error_set(err, WS_EINPUT, "%s:%d: too many points (at most %d)", path, line, MAX_POINTS);
    return ws_error_set(err, WS_EINTERNAL, "%s:%d: out of memory", path, line);
}

static void pts_free(pts *p) {
    free(p->y);
    free(p->z);
    free(p->line);
    memset(p, 0, sizeof *p);
}

static char *trim(char *s) {
    while (isspace((unsigned char)*s)) s++;
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1])) s[--n] = 0;
    return s;
}

/* Parses two or three numbers from a point line into y, z. Returns 0, or -1 for garbage. */
static int parse_point(char *s, double *y, double *z) {
    for (char *c = s; *c; c++)
        if (*c == ',' || *c == ';' || *c == '\t') *c = ' ';
    double v[3];
    int nv = 0;
    char *p = s;
    while (*p) {
        while (*p == ' ') p++;
        if (!*p) break;
        if (nv == 3) return -1;
        char *end;
        errno = 0;
        v[nv] = strtod(p, &end);
        if (end == p || (*end && *end != ' ')) return -1;
        nv++;
        p = end;
    }
    if (nv < 2) return -1;
    *y = v[0];
    *z = v[1];
    return 0;
}

static int read_text(const char *path, FILE *fp, pts *p, int *kind, ws_error *err) {
    char buf[1024];
    int line = 0;
    double unit = 1e-3; /* default mm */
    *kind = WS_PROFILE_ANY;
    while (fgets(buf, sizeof buf, fp)) {
        line++;
        if (!strchr(buf, '\n') && !feof(fp))
            return ws_error_set(err, WS_EINPUT, "%s:%d: line too long", path, line);
        char *hash = strchr(buf, '#');
        if (hash) {
            char *d = trim(hash + 1);
            if (strncasecmp(d, "units:", 6) == 0) {
                char *u = trim(d + 6);
                if (p->n) return ws_error_set(err, WS_EINPUT, "%s:%d: 'units:' must come before the points", path, line);
                if (strcmp(u, "mm") == 0) unit = 1e-3;
                else if (strcmp(u, "m") == 0) unit = 1.0;
                else return ws_error_set(err, WS_EINPUT, "%s:%d: unknown units '%s' (use mm or m)", path, line, u);
            } else if (strncasecmp(d, "kind:", 5) == 0) {
                char *k = trim(d + 5);
                if (strcasecmp(k, "wheel") == 0) *kind = WS_PROFILE_WHEEL;
                else if (strcasecmp(k, "rail") == 0) *kind = WS_PROFILE_RAIL;
                else return ws_error_set(err, WS_EINPUT, "%s:%d: unknown kind '%s' (wheel or rail)", path, line, k);
            }
            *hash = 0;
        }
        char *s = trim(buf);
        if (!*s) continue;
        if (p->n == 0 && isalpha((unsigned char)s[0]) && strncasecmp(s, "nan", 3) != 0 &&
            strncasecmp(s, "inf", 3) != 0)
            continue; /* a column-title line such as "y_mm z_mm" before the first point */
        double y, z;
        if (parse_point(s, &y, &z))
            return ws_error_set(err, WS_EINPUT, "%s:%d: expected 'y z' (two numbers), got '%.60s'", path, line, s);
        if (!isfinite(y) || !isfinite(z))
            return ws_error_set(err, WS_EINPUT, "%s:%d: not a finite number", path, line);
        int prc = pts_push(p, y * unit, z * unit, line);
        if (prc) return too_many(prc, path, line, err);
    }
    if (ferror(fp)) return ws_error_set(err, WS_EINPUT, "%s: read error", path);
    return WS_OK;
}

/* SIMPACK / CONTACT profile (.prw wheel, .prr rail). */
static int read_simpack(const char *path, FILE *fp, pts *p, int *kind, ws_error *err) {
    char buf[1024];
    int line = 0, inpoints = 0, seen_points = 0, inheader = 0;
    double lenf = 1.0, angf = 1.0, shy = 0, shz = 0, rot = 0, bymin = 1, bymax = 0, bzmin = 1, bzmax = 0;
    double smooth = 0;
    int mir_y = 0, mir_z = 0, inv = 0, rot_line = 0, smooth_line = 0;
    *kind = WS_PROFILE_ANY;
    pts raw = {0};
    int rc = WS_OK;
    while (fgets(buf, sizeof buf, fp)) {
        line++;
        if (!strchr(buf, '\n') && !feof(fp)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: line too long", path, line); goto done; }
        /* comments: '!' or '%' outside quotes */
        int q = 0;
        for (char *c = buf; *c; c++) {
            if (*c == '\'') q = !q;
            if (!q && (*c == '!' || *c == '%')) { *c = 0; break; }
        }
        char *s = trim(buf);
        if (!*s) continue;
        if (inpoints) {
            if (strcasecmp(s, "point.end") == 0) { inpoints = 0; continue; }
            double y, z;
            if (parse_point(s, &y, &z)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: expected 'y z [weight]', got '%.60s'", path, line, s); goto done; }
            if (!isfinite(y) || !isfinite(z)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: not a finite number", path, line); goto done; }
            int prc = pts_push(&raw, y, z, line);
            if (prc) { rc = too_many(prc, path, line, err); goto done; }
            continue;
        }
        if (strcasecmp(s, "point.begin") == 0) { inpoints = 1; seen_points = 1; continue; }
        if (!strcasecmp(s, "header.begin")) { inheader = 1; continue; }
        if (!strcasecmp(s, "header.end")) { inheader = 0; continue; }
        if (!strcasecmp(s, "spline.begin") ||
            !strcasecmp(s, "spline.end"))
            continue;
        char *eq = strchr(s, '=');
        if (!eq) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: expected 'key = value', got '%.60s'", path, line, s); goto done; }
        *eq = 0;
        char *key = trim(s), *val = trim(eq + 1);
        if (val[0] == '\'') continue; /* quoted text: file, comment */
        char *end;
        double v = strtod(val, &end);
        if (end == val || *trim(end)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: %s: '%s' is not a number", path, line, key, val); goto done; }
        if (!isfinite(v)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: %s: not finite", path, line, key); goto done; }
        if (!strcasecmp(key, "type") && inheader) { /* spline.type is the source-file type */
            if (v == 0) *kind = WS_PROFILE_RAIL;
            else if (v == 1) *kind = WS_PROFILE_WHEEL;
            else { rc = ws_error_set(err, WS_EINPUT, "%s:%d: type must be 0 (rail) or 1 (wheel)", path, line); goto done; }
        } else if (!strcasecmp(key, "type")) {
        } else if (!strcasecmp(key, "units.len.f")) {
            if (!(v > 0)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: units.len.f must be > 0", path, line); goto done; }
            lenf = v;
        } else if (!strcasecmp(key, "units.ang.f")) {
            if (!(v > 0)) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: units.ang.f must be > 0", path, line); goto done; }
            angf = v;
        } else if (!strcasecmp(key, "shift.y")) shy = v;
        else if (!strcasecmp(key, "shift.z")) shz = v;
        else if (!strcasecmp(key, "rotate")) { rot = v; rot_line = line; }
        else if (!strcasecmp(key, "bound.y.min")) bymin = v;
        else if (!strcasecmp(key, "bound.y.max")) bymax = v;
        else if (!strcasecmp(key, "bound.z.min")) bzmin = v;
        else if (!strcasecmp(key, "bound.z.max")) bzmax = v;
        else if (!strcasecmp(key, "mirror.y")) mir_y = v != 0;
        else if (!strcasecmp(key, "mirror.z")) mir_z = v != 0;
        else if (!strcasecmp(key, "inversion")) inv = v != 0;
        else if (!strcasecmp(key, "approx.smooth")) { smooth = v; smooth_line = line; }
        /* other keys (version, point.dist.min, file.mtime, ...) do not change the points */
    }
    (void)angf;
    if (inpoints) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: end of file inside point.begin (no point.end)", path, line); goto done; }
    if (!seen_points) { rc = ws_error_set(err, WS_EINPUT, "%s: no point.begin ... point.end block", path); goto done; }
    if (rot != 0) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: rotate != 0 is not supported (rotate the points first)", path, rot_line); goto done; }
    if (smooth != 0) { rc = ws_error_set(err, WS_EINPUT, "%s:%d: approx.smooth != 0 is not supported (wagonsim interpolates)", path, smooth_line); goto done; }
    /* SIMPACK's processing order (as numbered in its file comments): shift, rotate, bounds, mirror,
     * inversion, units. */
    for (int i = 0; i < raw.n; i++) {
        int k = inv ? raw.n - 1 - i : i;
        double y = raw.y[k] + shy, z = raw.z[k] + shz;
        if (bymin < bymax && (y < bymin || y > bymax)) continue;
        if (bzmin < bzmax && (z < bzmin || z > bzmax)) continue;
        if (mir_y) y = -y;
        if (mir_z) z = -z;
        if (pts_push(p, y / lenf, z / lenf, raw.line[k])) { rc = ws_error_set(err, WS_EINTERNAL, "%s: out of memory", path); goto done; }
    }
done:
    pts_free(&raw);
    return rc;
}

static int finish(ws_profile *pr, pts *p, const char *path, ws_error *err) {
    if (p->n < WS_PROFILE_MIN_POINTS)
        return ws_error_set(err, WS_EINPUT, "%s: %d point%s; a profile needs at least %d", path, p->n,
                            p->n == 1 ? "" : "s", WS_PROFILE_MIN_POINTS);
    if (p->n >= 2 && p->y[1] < p->y[0]) { /* decreasing: reverse */
        for (int i = 0, j = p->n - 1; i < j; i++, j--) {
            double t = p->y[i]; p->y[i] = p->y[j]; p->y[j] = t;
            t = p->z[i]; p->z[i] = p->z[j]; p->z[j] = t;
            int l = p->line[i]; p->line[i] = p->line[j]; p->line[j] = l;
        }
    }
    for (int i = 1; i < p->n; i++)
        if (!(p->y[i] > p->y[i - 1]))
            return ws_error_set(err, WS_EINPUT, "%s:%d: y is not strictly monotonic (%.6g mm after %.6g mm on line %d)",
                                path, p->line[i], p->y[i] * 1e3, p->y[i - 1] * 1e3, p->line[i - 1]);
    double ext = p->y[p->n - 1] - p->y[0], zmin = p->z[0], zmax = p->z[0];
    for (int i = 1; i < p->n; i++) {
        if (p->z[i] < zmin) zmin = p->z[i];
        if (p->z[i] > zmax) zmax = p->z[i];
    }
    /* A wheel or rail head is a few cm to ~20 cm wide: anything outside 5 mm .. 0.5 m is a unit error. */
    if (ext < 5e-3 || ext > 0.5 || zmax - zmin > 0.3)
        return ws_error_set(err, WS_EINPUT, "%s:%d: the profile spans %.6g m laterally and %.6g m in height: not plausible, wrong units?",
                            path, p->line[p->n - 1], ext, zmax - zmin);
    pr->n = p->n;
    pr->y = p->y;
    pr->z = p->z;
    p->y = p->z = NULL;
    pr->ymin = pr->y[0];
    pr->ymax = pr->y[pr->n - 1];
    pr->sp = calloc(1, sizeof *pr->sp);
    if (!pr->sp) return ws_error_set(err, WS_EINTERNAL, "out of memory");
    if (ws_cspline_init(&pr->sp->s, pr->y, pr->z, pr->n))
        return ws_error_set(err, WS_EINTERNAL, "%s: spline construction failed", path);
    return WS_OK;
}

static ws_profile *new_profile(const char *name, int kind, int shape) {
    ws_profile *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    snprintf(p->name, sizeof p->name, "%s", name);
    p->kind = kind;
    p->shape = shape;
    return p;
}

void ws_profile_free(ws_profile *p) {
    if (!p) return;
    if (p->sp) {
        ws_cspline_free(&p->sp->s);
        free(p->sp);
    }
    free(p->y);
    free(p->z);
    free(p);
}

static int ends_with(const char *s, const char *suf) {
    size_t n = strlen(s), m = strlen(suf);
    return n >= m && strcasecmp(s + n - m, suf) == 0;
}

static int load_file(const char *name, const char *path, int kind, ws_profile **out, ws_error *err) {
    FILE *fp = ws_open_regular(path);
    if (!fp)
        return ws_error_set(err, WS_EINPUT, "%s: cannot open profile: %s", path,
                            errno == EINVAL ? "not a regular file" : strerror(errno));
    pts p = {0};
    int fkind = WS_PROFILE_ANY, rc;
    if (ends_with(path, ".prw") || ends_with(path, ".prr")) rc = read_simpack(path, fp, &p, &fkind, err);
    else rc = read_text(path, fp, &p, &fkind, err);
    fclose(fp);
    if (rc) { pts_free(&p); return rc; }
    if (fkind == WS_PROFILE_ANY && ends_with(path, ".prw")) fkind = WS_PROFILE_WHEEL;
    if (fkind == WS_PROFILE_ANY && ends_with(path, ".prr")) fkind = WS_PROFILE_RAIL;
    if (kind != WS_PROFILE_ANY && fkind != WS_PROFILE_ANY && fkind != kind) {
        pts_free(&p);
        return ws_error_set(err, WS_EINPUT, "%s: is a %s profile, a %s profile is needed", path,
                            fkind == WS_PROFILE_WHEEL ? "wheel" : "rail", kind == WS_PROFILE_WHEEL ? "wheel" : "rail");
    }
    if (fkind == WS_PROFILE_ANY) fkind = kind;
    if (fkind == WS_PROFILE_ANY) {
        pts_free(&p);
        return ws_error_set(err, WS_EINPUT, "%s: says neither 'kind: wheel' nor 'kind: rail'", path);
    }
    ws_profile *pr = new_profile(name, fkind, WS_SHAPE_TABLE);
    if (!pr) { pts_free(&p); return ws_error_set(err, WS_EINTERNAL, "out of memory"); }
    snprintf(pr->source, sizeof pr->source, "%s", path);
    rc = finish(pr, &p, path, err);
    pts_free(&p);
    if (rc) { ws_profile_free(pr); return rc; }
    *out = pr;
    return WS_OK;
}

int ws_profile_load(const char *name, int kind, ws_profile **out, ws_error *err) {
    *out = NULL;
    if (!name || !*name) return ws_error_set(err, WS_EINPUT, "empty profile name");
    if (strncasecmp(name, "cone:", 5) == 0) {
        char *end;
        double g = strtod(name + 5, &end);
        if (end == name + 5 || *end || !isfinite(g) || g < 0 || g > 1)
            return ws_error_set(err, WS_EINPUT, "profile '%s': cone:G needs a conicity 0 <= G <= 1", name);
        if (kind == WS_PROFILE_RAIL) return ws_error_set(err, WS_EINPUT, "profile '%s' is a wheel, a rail is needed", name);
        ws_profile *p = new_profile(name, WS_PROFILE_WHEEL, WS_SHAPE_CONE);
        if (!p) return ws_error_set(err, WS_EINTERNAL, "out of memory");
        snprintf(p->source, sizeof p->source, "analytic");
        p->cone = g;
        p->ymin = -0.070; /* the extent of an EN 13715 tread, m */
        p->ymax = 0.060;
        *out = p;
        return WS_OK;
    }
    if (strcasecmp(name, "knife") == 0) {
        if (kind == WS_PROFILE_WHEEL) return ws_error_set(err, WS_EINPUT, "profile 'knife' is a rail, a wheel is needed");
        ws_profile *p = new_profile("knife", WS_PROFILE_RAIL, WS_SHAPE_KNIFE);
        if (!p) return ws_error_set(err, WS_EINTERNAL, "out of memory");
        snprintf(p->source, sizeof p->source, "analytic");
        p->ymin = p->ymax = 0;
        *out = p;
        return WS_OK;
    }
    if (strchr(name, '/') || ends_with(name, ".txt") || ends_with(name, ".prw") || ends_with(name, ".prr"))
        return load_file(name, name, kind, out, err);
    char low[WS_PROFILE_NAME_MAX];
    size_t n = strlen(name);
    if (n >= sizeof low) return ws_error_set(err, WS_EINPUT, "profile name too long");
    for (size_t i = 0; i <= n; i++) low[i] = (char)tolower((unsigned char)name[i]);
    static const char *const exts[] = {".txt", ".prw", ".prr"};
    char path[1024];
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/profiles/%s%s", ws_asset_dir(), low, exts[i]);
        if (access(path, F_OK) == 0) return load_file(low, path, kind, out, err);
    }
    return ws_error_set(err, WS_EINPUT, "unknown profile '%s' (no %s/profiles/%s.txt; built in: cone:G, knife)",
                        name, ws_asset_dir(), low);
}

int ws_profile_from_points(const char *name, int kind, const double *y, const double *z, int n,
                           ws_profile **out, ws_error *err) {
    *out = NULL;
    if (kind != WS_PROFILE_WHEEL && kind != WS_PROFILE_RAIL) return ws_error_set(err, WS_EINPUT, "%s: kind must be wheel or rail", name);
    pts p = {0};
    for (int i = 0; i < n; i++) {
        if (!isfinite(y[i]) || !isfinite(z[i])) { pts_free(&p); return ws_error_set(err, WS_EINPUT, "%s: point %d not finite", name, i + 1); }
        if (pts_push(&p, y[i], z[i], i + 1)) { pts_free(&p); return ws_error_set(err, WS_EINTERNAL, "out of memory"); }
    }
    ws_profile *pr = new_profile(name, kind, WS_SHAPE_TABLE);
    if (!pr) { pts_free(&p); return ws_error_set(err, WS_EINTERNAL, "out of memory"); }
    snprintf(pr->source, sizeof pr->source, "points");
    int rc = finish(pr, &p, name, err);
    pts_free(&p);
    if (rc) { ws_profile_free(pr); return rc; }
    *out = pr;
    return WS_OK;
}

int ws_profile_eval(const ws_profile *p, double y, double *z, double *dz, double *d2z) {
    double zz, d1, d2;
    int out = 0;
    if (p->shape == WS_SHAPE_CONE) {
        zz = -p->cone * y; /* F = -G S: radius falls towards the field side */
        d1 = -p->cone;
        d2 = 0;
        out = y < p->ymin || y > p->ymax;
    } else if (p->shape == WS_SHAPE_KNIFE) {
        zz = y == 0 ? 0 : INFINITY;
        d1 = 0;
        d2 = 0;
        out = y != 0;
    } else if (y < p->ymin || y > p->ymax) {
        double ye = y < p->ymin ? p->ymin : p->ymax;
        double ze;
        ws_cspline_eval(&p->sp->s, ye, &ze, &d1, NULL);
        zz = ze + d1 * (y - ye);
        d2 = 0;
        out = 1;
    } else {
        ws_cspline_eval(&p->sp->s, y, &zz, &d1, &d2);
    }
    if (z) *z = zz;
    if (dz) *dz = d1;
    if (d2z) *d2z = d2;
    return out;
}

/* y in [a, b] where z(y) = target, z - target changing sign on [a, b]; bisection to 1e-12 m. */
static double cross(const ws_profile *p, double a, double b, double target) {
    double za, zb;
    ws_profile_eval(p, a, &za, NULL, NULL);
    ws_profile_eval(p, b, &zb, NULL, NULL);
    for (int i = 0; i < 200 && b - a > 1e-13; i++) {
        double m = 0.5 * (a + b), zm;
        ws_profile_eval(p, m, &zm, NULL, NULL);
        if ((zm - target) * (za - target) <= 0) { b = m; zb = zm; }
        else { a = m; za = zm; }
    }
    (void)zb;
    return 0.5 * (a + b);
}

int ws_profile_wheel_checks(const ws_profile *p, ws_wheel_checks *c, ws_error *err) {
    memset(c, 0, sizeof *c);
    if (p->kind != WS_PROFILE_WHEEL || p->shape != WS_SHAPE_TABLE || p->ymin >= 0)
        return ws_error_set(err, WS_EINPUT, "%s: not a wheel profile with a flange", p->name);
    double z0;
    ws_profile_eval(p, 0, &z0, NULL, NULL);
    /* flange tip: maximum of z on the flange side, by a 0.01 mm scan refined by golden section */
    const double h = 1e-5;
    double best = p->ymin, zb = -INFINITY;
    for (double y = p->ymin; y <= 0; y += h) {
        double z;
        ws_profile_eval(p, y, &z, NULL, NULL);
        if (z > zb) { zb = z; best = y; }
    }
    double a = fmax(p->ymin, best - h), b = fmin(0, best + h);
    const double g = 0.5 * (sqrt(5.0) - 1);
    for (int i = 0; i < 100 && b - a > 1e-12; i++) {
        double x1 = b - g * (b - a), x2 = a + g * (b - a), z1, z2;
        ws_profile_eval(p, x1, &z1, NULL, NULL);
        ws_profile_eval(p, x2, &z2, NULL, NULL);
        if (z1 > z2) b = x2;
        else a = x1;
    }
    c->flange_tip_y = 0.5 * (a + b);
    double ztip;
    ws_profile_eval(p, c->flange_tip_y, &ztip, NULL, NULL);
    c->flange_height = ztip - z0;
    if (c->flange_height < 0.010)
        return ws_error_set(err, WS_EINPUT, "%s: flange height %.3f mm: not a flanged wheel", p->name, c->flange_height * 1e3);
    c->back_y = p->ymin;
    double y10 = cross(p, c->flange_tip_y, 0, z0 + 0.010);
    double y2 = cross(p, c->flange_tip_y, y10, ztip - 0.002);
    c->flange_thickness = y10 - p->ymin;
    c->qr = y10 - y2;
    return WS_OK;
}
