#include <ct/core/common/Error.h>
#include <ct/optcon/lqr/OrderedSchur.h>

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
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

void solveCAREHamiltonian(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                          const Eigen::MatrixXd& Q, bool iterative, Eigen::MatrixXd& P) {
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd H(2 * n, 2 * n);
    H << A, -G, -Q, -A.transpose();
    if (!iterative) {
        Eigen::MatrixXd U;
        const int numStable = orderedRealSchur(H, U);
        if (numStable != n) {
            std::ostringstream os;
            os << "CARE::solve: the Hamiltonian has " << numStable << " stable eigenvalues, not "
               << n
               << ": no stabilising solution ((A, B) not stabilisable or (A, Q) with "
                  "unobservable modes on the imaginary axis)";
            throw ct::Error(os.str());
        }
        const Eigen::MatrixXd X1 = U.topLeftCorner(n, n), X2 = U.bottomLeftCorner(n, n);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(X1.transpose());
        if (!lu.isInvertible())
            throw ct::Error(
                "CARE::solve: no stabilising solution: the stable subspace of the Hamiltonian is "
                "not a graph (U11 singular; is (A, B) stabilisable?)");
        P = lu.solve(X2.transpose()).transpose();
    } else {
        Eigen::MatrixXd Z = H, Znext;
        const double dim = static_cast<double>(2 * n);
        bool converged = false;
        for (int iter = 0; iter < 100 && !converged; ++iter) {
            Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
            const double det = std::abs(lu.determinant());
            if (!(det > 0.0) || !std::isfinite(det))
                throw ct::Error(
                    "CARE::solve (iterative): the Hamiltonian has eigenvalues on the imaginary "
                    "axis; no stabilising solution");
            const double c = std::pow(det, 1.0 / dim);
            Znext = 0.5 * (Z / c + c * lu.inverse());
            const double change = (Znext - Z).cwiseAbs().colwise().sum().maxCoeff();
            converged = change <= 1e-13 * Znext.cwiseAbs().colwise().sum().maxCoeff();
            Z.swap(Znext);
        }
        if (!converged)
            throw ct::Error(
                "CARE::solve (iterative): the sign iteration did not converge in 100 iterations");
        const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
        Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
        lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
        rhs << -(Z.topLeftCorner(n, n) + I), -Z.bottomLeftCorner(n, n);
        P = lhs.colPivHouseholderQr().solve(rhs);
    }
    P = (0.5 * (P + P.transpose())).eval();
    if (!P.allFinite())
        throw ct::Error("CARE::solve: the solution is not finite");
}

}  // namespace optcon
}  // namespace ct
