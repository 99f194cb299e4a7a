/* Internal: planet gravity (point mass + zonal J2, J3, J4) and the tidal
 * difference g(R + d) - g(R) that the relative formulation integrates. */
#ifndef TB_GRAVITY_H
#define TB_GRAVITY_H

#include <stdbool.h>

typedef struct {
  double mu, Re, J2, J3, J4;
  /* The planet's axis in the frame of the computation (unit vector); all
   * zeros means +z. The simulator works in the frame of the initial orbit
   * plane, where the pole is tilted by the inclination. */
  double pole[3];
} tb_gravity_model;

bool tb_gravity_has_zonal(const tb_gravity_model *g);

/* Potential per unit mass U(r) (so that a = -grad U), J/kg. */
double tb_gravity_potential(const tb_gravity_model *g, const double r[3]);

/* Full acceleration at r. */
void tb_gravity_accel(const tb_gravity_model *g, const double r[3], double a[3]);

/* Acceleration difference g(R + d) - g(R), free of the cancellation of
 * subtracting two nearly equal 9 m/s^2 vectors (see docs/simulator.md). */
void tb_gravity_tidal(const tb_gravity_model *g, const double R[3], const double d[3],
                      double a[3]);

/* Gradient da_i/dr_j at r, row-major 3x3. */
void tb_gravity_gradient(const tb_gravity_model *g, const double r[3], double G[9]);

#endif
