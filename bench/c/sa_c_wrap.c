/* The generated C of the K-1207i (generated/c/k1207i.c) behind the peer bench's uniform
   C ABI, as "swingarm_c": the six symbols sac_<variant> beside the Rust binding's
   sa_<variant>. The all-joint variants call the flat entry points, the joint-2 variants
   the flat per-joint ones; every output is written by the generated function itself. */
#include "k1207i.h"

void sac_all_tgh(const double *q, double *t, double *g, double *h)
{
    swingarm_swing_state states[7];
    k1207i_hessians_into(q, t, g, h, states);
}

void sac_all_tg(const double *q, double *t, double *g, double *h)
{
    swingarm_swing_state states[7];
    (void)h;
    k1207i_gradients_into(q, t, g, states);
}

void sac_all_t(const double *q, double *t, double *g, double *h)
{
    swingarm_swing_state states[7];
    (void)g;
    (void)h;
    k1207i_values_into(q, t, states);
}

void sac_j2_tgh(const double *q, double *t, double *g, double *h)
{
    (void)k1207i_hessian_joint_2_into(q, t, g, h);
}

void sac_j2_tg(const double *q, double *t, double *g, double *h)
{
    (void)h;
    (void)k1207i_gradient_joint_2_into(q, t, g);
}

void sac_j2_t(const double *q, double *t, double *g, double *h)
{
    (void)g;
    (void)h;
    (void)k1207i_value_joint_2_into(q, t);
}
