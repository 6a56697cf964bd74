/* Private to src/contact: a table profile's spline, for geom.c's inline evaluation of the wheel
 * (ws_profile_eval's table branch, without the call). */
#ifndef WS_CONTACT_PROFILE_INTERNAL_H
#define WS_CONTACT_PROFILE_INTERNAL_H

#include "contact/cspline.h"
#include "wagonsim/profile.h"

struct ws_profile_spline {
    ws_cspline s; /* natural cubic spline z(y): C2, so curvature is continuous (Hertz needs it) */
};

#endif
