#include <ct/core/common/Error.h>
#include <ct/optcon/lqr/OrderedSchur.h>

#include <string>
#include <vector>

extern "C" {
// LAPACK (Debian liblapack): real Schur factorisation with optional eigenvalue ordering.
void dgees_(const char* jobvs, const char* sort, int (*select)(const double*, const double*),
            const int* n, double* a, const int* lda, int* sdim, double* wr, double* wi, double* vs,
            const int* ldvs, double* work, const int* lwork, int* bwork, int* info);
}

namespace ct {
namespace optcon {

namespace {
int negativeRealPart(const double* re, const double* /*im*/) {
    return *re < 0.0 ? 1 : 0;
}
}  // namespace

int orderedRealSchur(const Eigen::MatrixXd& M, Eigen::MatrixXd& U) {
    if (M.rows() != M.cols())
        throw ct::Error("orderedRealSchur: the matrix must be square, got " +
                        std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
    if (!M.allFinite())
        throw ct::Error("orderedRealSchur: the matrix has non-finite entries");
    const int n = static_cast<int>(M.rows());
    Eigen::MatrixXd T = M;
    U.resize(n, n);
    std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
    std::vector<int> bwork(static_cast<std::size_t>(n));
    int sdim = 0, info = 0, lwork = -1;
    double query = 0.0;
    const char jobvs = 'V', sort = 'S';
    dgees_(&jobvs, &sort, negativeRealPart, &n, T.data(), &n, &sdim, wr.data(), wi.data(), U.data(),
           &n, &query, &lwork, bwork.data(), &info);
    lwork = static_cast<int>(query);
    std::vector<double> work(static_cast<std::size_t>(std::max(lwork, 1)));
    dgees_(&jobvs, &sort, negativeRealPart, &n, T.data(), &n, &sdim, wr.data(), wi.data(), U.data(),
           &n, work.data(), &lwork, bwork.data(), &info);
    if (info != 0)
        throw ct::Error(
            "orderedRealSchur: LAPACK dgees failed with info = " + std::to_string(info) +
            (info == n + 2 ? " (eigenvalues too close to the imaginary axis to order)" : ""));
    return sdim;
}

}  // namespace optcon
}  // namespace ct
