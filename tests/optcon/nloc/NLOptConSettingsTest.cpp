// Settings files: the original toolbox's INFO keys and spellings load, JSON loads, and every
// mistake is an error that names the file and the key.
#include <gtest/gtest.h>

#include <ct/optcon/nloc/NLOptConSettings.h>
#include <unistd.h>
#include <fstream>

using namespace ct::optcon;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
    char tmpl[] = "/tmp/ct-settings-XXXXXX";
    const std::string path = std::string(::mkdtemp(tmpl)) + "/" + name;
    std::ofstream(path) << text;
    return path;
}
std::string errorOf(const std::string& text, const std::string& name = "solver.info") {
    NLOptConSettings s;
    try {
        s.load(writeFile(name, text), false, "ilqr");
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(NLOptConSettings, LoadsTheOriginalInfoFormat) {
    const std::string file = writeFile("solver.info", R"(
ilqr
{
    integrator RK4
    useSensitivityIntegrator true
    discretization Forward_euler
    nlocp_algorithm GNMS
    dt 0.005
    K_sim 2
    K_shot 5
    epsilon 1e-6
    max_iterations 7
    min_cost_improvement 1e-9
    maxDefectSum 1e-6
    meritFunctionRho 3.5
    nThreads 2
    nThreadsEigen 4
    recordSmallestEigenvalue true
    locp_solver HPIPM_SOLVER
    printSummary false
    line_search
    {
        type ARMIJO
        alpha_0 0.8
        n_alpha 0.4
        maxIterations 12
    }
}
)");
    NLOptConSettings s;
    s.load(file, false, "ilqr");
    EXPECT_EQ(s.integrator, ct::core::RK4);
    EXPECT_TRUE(s.useSensitivityIntegrator);
    EXPECT_EQ(s.discretization, NLOptConSettings::APPROXIMATION::FORWARD_EULER);
    EXPECT_EQ(s.nlocp_algorithm, NLOptConSettings::GNMS);
    EXPECT_DOUBLE_EQ(s.dt, 0.005);
    EXPECT_EQ(s.K_sim, 2);
    EXPECT_EQ(s.K_shot, 5);
    EXPECT_DOUBLE_EQ(s.epsilon, 1e-6);
    EXPECT_EQ(s.max_iterations, 7);
    EXPECT_DOUBLE_EQ(s.min_cost_improvement, 1e-9);
    EXPECT_DOUBLE_EQ(s.meritFunctionRho, 3.5);
    EXPECT_EQ(s.nThreads, 2);
    EXPECT_EQ(s.nThreadsEigen, 4);
    EXPECT_TRUE(s.recordSmallestEigenvalue);
    EXPECT_EQ(s.lqocp_solver, NLOptConSettings::HPIPM_SOLVER);  // the original's key locp_solver
    EXPECT_FALSE(s.printSummary);
    EXPECT_EQ(s.lineSearchSettings.type, LineSearchSettings::TYPE::ARMIJO);
    EXPECT_DOUBLE_EQ(s.lineSearchSettings.alpha_0, 0.8);
    EXPECT_DOUBLE_EQ(s.lineSearchSettings.n_alpha, 0.4);
    EXPECT_EQ(s.lineSearchSettings.maxIterations, 12);
}

TEST(NLOptConSettings, LoadsJson) {
    NLOptConSettings s;
    s.load(writeFile("solver.json",
                     R"({"ilqr": {"nlocp_algorithm": "ILQR", "dt": "0.01",
                         "line_search": {"active": "false"}}})"),
           false, "ilqr");
    EXPECT_EQ(s.nlocp_algorithm, NLOptConSettings::ILQR);
    EXPECT_DOUBLE_EQ(s.dt, 0.01);
    EXPECT_EQ(s.lineSearchSettings.type, LineSearchSettings::TYPE::NONE);
}

TEST(NLOptConSettings, ErrorsNameTheFileAndTheKey) {
    std::string e = errorOf("ilqr\n{\n  integrater RK4\n}\n");
    EXPECT_NE(e.find("integrater"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
    EXPECT_NE(e.find("solver.info"), std::string::npos) << e;
    e = errorOf("ilqr\n{\n  integrator RK5\n}\n");
    EXPECT_NE(e.find("RK5"), std::string::npos) << e;
    e = errorOf("ilqr\n{\n  dt fast\n}\n");
    EXPECT_NE(e.find("'dt'"), std::string::npos) << e;
    e = errorOf("ilqr\n{\n  dt -0.1\n}\n");
    EXPECT_NE(e.find("dt must be"), std::string::npos) << e;
    e = errorOf("ilqr\n{\n  K_shot 2.5\n}\n");
    EXPECT_NE(e.find("K_shot"), std::string::npos) << e;
    e = errorOf("ilqr\n{\n  line_search\n  {\n    alpha 1\n  }\n}\n");
    EXPECT_NE(e.find("ilqr.line_search"), std::string::npos) << e;
    e = errorOf("gnms\n{\n  dt 0.1\n}\n");
    EXPECT_NE(e.find("no block named 'ilqr'"), std::string::npos) << e;
    e = errorOf("ilqr\n{\n  dt 0.1\n");  // unbalanced brace
    EXPECT_NE(e.find("malformed"), std::string::npos) << e;
    NLOptConSettings s;
    try {
        s.load("/nonexistent/solver.info");
        FAIL();
    } catch (const ct::Error& err) {
        EXPECT_NE(std::string(err.what()).find("/nonexistent/solver.info"), std::string::npos);
    }
}

// The constrained LQ solver's keys: the original's lqocp_solver and lqoc_solver_settings block,
// plus the interior point's tolerances; wrong values and unknown keys are errors naming them.
TEST(NLOptConSettings, LoadsTheLQSolverKeys) {
    NLOptConSettings s;
    s.load(writeFile("solver.info", R"(
ilqr
{
    lqocp_solver HPIPM_SOLVER
    maxConstraintViolation 1e-5
    lqoc_solver_settings
    {
        num_lqoc_iterations 7
        lqoc_debug_print false
        tolComplementarity 1e-9
    }
}
)"),
           false, "ilqr");
    EXPECT_EQ(s.lqocp_solver, NLOptConSettings::HPIPM_SOLVER);
    EXPECT_DOUBLE_EQ(s.maxConstraintViolation, 1e-5);
    EXPECT_EQ(s.lqoc_solver_settings.num_lqoc_iterations, 7);
    EXPECT_EQ(s.lqoc_solver_settings.ipmSettings().maxIterations, 7);
    EXPECT_DOUBLE_EQ(s.lqoc_solver_settings.ipm.tolComplementarity, 1e-9);
    EXPECT_EQ(toString(s.lqocp_solver), "HPIPM_SOLVER");

    const std::string badSolver = errorOf("ilqr\n{\n lqocp_solver QPOASES\n}\n");
    EXPECT_NE(badSolver.find("lqocp_solver"), std::string::npos) << badSolver;
    const std::string badKey =
        errorOf("ilqr\n{\n lqoc_solver_settings\n {\n  num_iterations 3\n }\n}\n");
    EXPECT_NE(badKey.find("num_iterations"), std::string::npos) << badKey;
    const std::string badCount =
        errorOf("ilqr\n{\n lqoc_solver_settings\n {\n  num_lqoc_iterations 0\n }\n}\n");
    EXPECT_NE(badCount.find("maxIterations"), std::string::npos) << badCount;
    const std::string badTol = errorOf("ilqr\n{\n maxConstraintViolation -1\n}\n");
    EXPECT_NE(badTol.find("maxConstraintViolation"), std::string::npos) << badTol;
}

TEST(NLOptConSettings, BoundsWhatWouldExhaustMemoryOrRunForHours) {
    for (const auto& [key, value] : {std::pair<const char*, const char*>{"nThreads", "100000"},
                                     {"nThreadsEigen", "0"},
                                     {"max_iterations", "5000000"},
                                     {"K_sim", "1000000000"}}) {
        const std::string e = errorOf(std::string("ilqr\n{\n  ") + key + " " + value + "\n}\n");
        EXPECT_NE(e.find(std::string(key) + " must be in [1, "), std::string::npos) << e;
    }
    NLOptConSettings s;
    s.nThreads = NLOptConSettings::kMaxThreads;
    s.max_iterations = NLOptConSettings::kMaxIterations;
    s.K_sim = NLOptConSettings::kMaxSubsteps;
    EXPECT_NO_THROW(s.validate());
}
