/* Private to src/contact: the per-step form of ws_geom_refine (wheelset_contact.c). */
#ifndef WS_CONTACT_GEOM_INTERNAL_H
#define WS_CONTACT_GEOM_INTERNAL_H

#include "wagonsim/contact_geom.h"

/* ws_geom_refine at roll cos cphi, sin sphi (the caller's, once per wheel), filling only gap, yw,
   delta, r, yr, yt and zt of out: the same bits as ws_geom_refine's, without the curvatures, A, B
   and gap_n that the lookup does not take (it keeps the table's shape). */
int ws_geom_refine_lean_(const ws_geom *g, int side, double y, double cphi, double sphi, double zc, double z, double lo,
                         double hi, ws_contact *out);

#endif
