/* A plain C program that uses ct-generated derivative code without linking ct. */
#include <math.h>
#include <stdio.h>

#include "pendulum_derivatives.h"

int main(void) {
    const double z[3] = {0.3, -0.2, 0.5};
    double work[64], J[pendulum_derivatives_jacobian_nnz + 1];
    if (pendulum_derivatives_jacobian_work_size() > 64) return 1;
    pendulum_derivatives_jacobian(z, J, work);
    double dense[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (int e = 0; e < pendulum_derivatives_jacobian_nnz; ++e)
        dense[pendulum_derivatives_jacobian_rows[e]][pendulum_derivatives_jacobian_cols[e]] = J[e];
    const double expected[2][3] = {{0, 1, 0}, {-9.81 * cos(0.3), -0.1, 1}};
    double err = 0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) err = fmax(err, fabs(dense[i][j] - expected[i][j]));
    printf("downstream codegen: max |J - analytic| = %g\n", err);
    return err < 1e-14 ? 0 : 1;
}
