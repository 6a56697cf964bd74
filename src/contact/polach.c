/* Polach's creep force law: O. Polach, "A fast wheel-rail forces calculation computer code",
 * Vehicle System Dynamics 33 suppl. (1999) 728-739.
 *
 * Notation of the paper: Q = N, f = mu, s_x = xi, s_y = eta, psi = phi.
 *   s_yC = s_y + psi a   if |s_y + psi a| > |s_y|,   else s_yC = s_y            (spin enlarges the
 *          effective lateral creepage only where it acts in the same sense as s_y; checked against
 *          the linear limit below: with the inverted condition a pure spin would give s_C = 0 and
 *          no force at all, which is wrong)
 *   s_C  = sqrt(s_x^2 + s_yC^2),  s = sqrt(s_x^2 + s_y^2)
 *   C_jk = sqrt((C11 s_x/s)^2 + (C22 s_y/s)^2)   (C22 for pure spin, s = 0)
 *   eps  = pi G a b C_jk s_C / (4 Q f)           (= (2/3) C pi a^2 b s_C/(Q f), C = 3 G C_jk/(8a))
 *   F    = (2 Q f/pi) [eps/(1 + eps^2) + atan(eps)]
 *   Fx = -F s_x/s_C;  Fy = -F s_y/s_C - Q F_yS psi/s_C  with the spin part
 *   K_M  = 1 + 6.3 (1 - exp(-a/b)),  eps_M = 8 b sqrt(ab) G C23 |s_yC| / (3 K_M Q f)
 *   d    = (eps_M^2 - 1)/(eps_M^2 + 1)
 *   F_yS = (9/16) a f K_M [eps_M (-d^3/3 + d^2/2 - 1/6) + (1/3)(1 - d^2)^(3/2)]
 * Limits (verified in tests/test_creep.c): eps -> 0 gives F -> G a b C_jk s_C (Kalker's linear
 * force along x or y); eps_M -> 0 gives d -> -1, bracket -> (2/3) eps_M, so
 * Q F_yS -> (9/16)(2/3)(8/3) a b sqrt(ab) G C23 |s_yC| = G (ab)^1.5 C23 |s_yC|, and for a pure spin
 * (s_yC = psi a, s_C = |psi| a) Fy -> -G (ab)^1.5 C23 psi: Kalker's linear spin force; eps -> inf
 * gives F -> f Q.
 *
 * Mz: Polach's method gives no spin moment. wagonsim returns Kalker's linear Mz scaled by the same
 * reduction F/(G a b C_jk s_C) as the force resultant - an SHE-like approximation, not Polach's. */
#include <math.h>

#include "contact/creep_internal.h"

/* |(x, y)| without hypot's overflow guard (glibc's hypot costs about as much as the rest of the law;
   creepages and coefficients are far from overflow) */
static double norm2(double x, double y) { return sqrt(x * x + y * y); }

void ws_creep_polach_(const ws_creep_in *in, const double c[4], ws_creep_out *out) {
    double a = in->a, b = in->b, G = in->G, Q = in->N, f = in->mu;
    double sx = in->xi, sy = in->eta, psi = in->phi;
    ws_creep_out lin;
    ws_creep_linear_(in, c, &lin);
    out->Fx = out->Fy = out->Mz = 0.0;
    if (!(Q * f > 0.0)) return;
    double syC = fabs(sy + psi * a) > fabs(sy) ? sy + psi * a : sy;
    double sC = norm2(sx, syC), s = norm2(sx, sy);
    if (!(sC > 0.0)) return; /* no creepage */
    double Cjk = s > 0.0 ? norm2(c[0] * sx / s, c[1] * sy / s) : c[1];
    double eps = M_PI * G * a * b * Cjk * sC / (4.0 * Q * f);
    double F = 2.0 * Q * f / M_PI * (eps / (1.0 + eps * eps) + atan(eps));
    double FyS = 0.0;
    if (psi != 0.0) {
        double KM = 1.0 + 6.3 * (1.0 - exp(-a / b));
        double epsM = 8.0 * b * sqrt(a * b) * G * c[2] * fabs(syC) / (3.0 * KM * Q * f);
        double e2 = epsM * epsM, d = (e2 - 1.0) / (e2 + 1.0);
        double br = epsM * (-d * d * d / 3.0 + d * d / 2.0 - 1.0 / 6.0) + (1.0 - d * d) * sqrt(1.0 - d * d) / 3.0;
        FyS = 9.0 / 16.0 * a * f * KM * br;
    }
    out->Fx = -F * sx / sC;
    out->Fy = -(F * sy + Q * FyS * psi) / sC;
    double Flin = G * a * b * Cjk * sC;
    out->Mz = lin.Mz * (Flin > 0.0 ? F / Flin : 1.0);
}
