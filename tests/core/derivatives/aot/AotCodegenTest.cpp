// Derivative code generated ahead of time at build time (ct_generate_code) equals Eigen AD.
#include <ct/core/core.h>
#include <gtest/gtest.h>

#include <vector>

#include "TestFunctions.h"
#include "ct_aot_test.h"

TEST(AheadOfTimeCodegen, GeneratedFunctionsMatchAD) {
    ct::core::DerivativesAD<3, 2> ad(ct_test::AotFunction{});
    const Eigen::Vector3d x(0.4, -0.3, 1.2);
    const Eigen::Vector2d w(0.7, -1.1);
    std::vector<double> work(64);
    ASSERT_LE(ct_aot_test_jacobian_work_size(), 64);
    ASSERT_LE(ct_aot_test_hessian_work_size(), 64);
    ASSERT_EQ(ct_aot_test_input_dim, 3);
    ASSERT_EQ(ct_aot_test_output_dim, 2);

    double y[2];
    ct_aot_test_forward(x.data(), y, work.data());
    EXPECT_LT(std::abs(y[0] - ad.forwardZero(x)(0)), 1e-15);

    std::vector<double> nz(ct_aot_test_jacobian_nnz);
    ct_aot_test_jacobian(x.data(), nz.data(), work.data());
    Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Zero();
    for (int e = 0; e < ct_aot_test_jacobian_nnz; ++e)
        J(ct_aot_test_jacobian_rows[e], ct_aot_test_jacobian_cols[e]) =
            nz[static_cast<std::size_t>(e)];
    EXPECT_LT((J - ad.jacobian(x)).cwiseAbs().maxCoeff(), 1e-14);

    double in[5] = {x(0), x(1), x(2), w(0), w(1)};
    std::vector<double> hz(ct_aot_test_hessian_nnz);
    ct_aot_test_hessian(in, hz.data(), work.data());
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int e = 0; e < ct_aot_test_hessian_nnz; ++e) {
        H(ct_aot_test_hessian_rows[e], ct_aot_test_hessian_cols[e]) =
            hz[static_cast<std::size_t>(e)];
        H(ct_aot_test_hessian_cols[e], ct_aot_test_hessian_rows[e]) =
            hz[static_cast<std::size_t>(e)];
    }
    EXPECT_LT((H - ad.hessian(x, w)).cwiseAbs().maxCoeff(), 1e-13);
}
