/* Natural cubic spline: GSL's construction, one-call evaluation (cspline.h). */
#include "cspline.h"

#include <gsl/gsl_spline.h>
#include <stdlib.h>
#include <string.h>

#include "core/gsl_quiet.h"

void ws_cspline_free(ws_cspline *s) {
    free(s->x);
    free(s->y);
    free(s->b);
    free(s->c);
    free(s->d);
    free(s->bin);
    memset(s, 0, sizeof *s);
}

int ws_cspline_init(ws_cspline *s, const double *x, const double *y, int n) {
    memset(s, 0, sizeof *s);
    if (n < 3) return -1;
    ws_gsl_quiet(); /* GSL must return errors, not abort */
    gsl_spline *g = gsl_spline_alloc(gsl_interp_cspline, (size_t)n);
    if (!g) return -1;
    if (gsl_spline_init(g, x, y, (size_t)n)) { gsl_spline_free(g); return -1; }
    size_t sz = (size_t)n * sizeof(double);
    s->x = malloc(sz);
    s->y = malloc(sz);
    s->b = malloc(sz);
    s->c = malloc(sz);
    s->d = malloc(sz);
    if (!s->x || !s->y || !s->b || !s->c || !s->d) { gsl_spline_free(g); ws_cspline_free(s); return -1; }
    s->n = n;
    memcpy(s->x, x, sz);
    memcpy(s->y, y, sz);
    /* GSL keeps half the second derivative at the knots (its c); at a knot its deriv2 is exactly
       2 c (the interval's own, t = 0), and the natural end has c = 0 */
    for (int i = 0; i < n - 1; i++) s->c[i] = 0.5 * gsl_spline_eval_deriv2(g, x[i], NULL);
    s->c[n - 1] = 0.0;
    gsl_spline_free(g);
    for (int i = 0; i < n - 1; i++) {
        double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i];
        s->b[i] = (dy / dx) - dx * (s->c[i + 1] + 2.0 * s->c[i]) / 3.0;
        s->d[i] = (s->c[i + 1] - s->c[i]) / (3.0 * dx);
    }
    s->b[n - 1] = s->d[n - 1] = 0.0;
    /* bins about as wide as the knot spacing: the walk from a bin's interval is a knot or two */
    s->nbin = 2 * (n - 1);
    s->bin0 = x[0];
    s->binw = (x[n - 1] - x[0]) / s->nbin;
    s->binv = 1.0 / s->binw;
    s->bin = malloc((size_t)(s->nbin + 1) * sizeof *s->bin);
    if (!s->bin || !(s->binw > 0)) { ws_cspline_free(s); return -1; }
    for (int k = 0, i = 0; k <= s->nbin; k++) {
        double xk = s->bin0 + k * s->binw;
        while (i < n - 2 && x[i + 1] <= xk) i++;
        s->bin[k] = i;
    }
    return 0;
}
