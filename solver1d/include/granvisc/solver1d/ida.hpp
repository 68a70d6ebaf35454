// granvisc solver1d: RAII wrappers for the SUNDIALS 6 objects an IDA solve needs, and the one
// place where SUNDIALS return flags are checked.
//
// Each SUNDIALS object (SUNContext, N_Vector, SUNMatrix, SUNLinearSolver, the IDA memory) is
// owned by one move-only wrapper that frees it in its destructor, so an exception thrown in
// the middle of a solve leaks nothing. check() turns a negative return flag into an IdaError
// whose message names the IDA function, the flag name (IDAGetReturnFlagName), the value of the
// independent variable reached (time in the 1D mode, downslope station in the quasi-2D mode)
// and the last message IDA's error handler produced (IDA never prints: its messages are
// captured here and returned as data).
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace granvisc::solver1d {

/// A failed SUNDIALS call: what(), plus the pieces for callers that want them.
struct IdaError : std::runtime_error {
    IdaError(const std::string& message, std::string function_, std::string flag_, double reached_)
        : std::runtime_error(message), function(std::move(function_)), flag(std::move(flag_)), reached(reached_) {}
    std::string function;  ///< e.g. "IDASolve"
    std::string flag;      ///< e.g. "IDA_CONV_FAIL"
    double reached;        ///< independent variable reached (t [s] or x [m])
};

/// The name of an IDA return flag (IDAGetReturnFlagName, whose malloc'ed string is freed here).
std::string ida_flag_name(int flag);

/// Tolerances and limits of one IDA integration, echoed in the output.
struct IdaOptions {
    double rtol = 1e-6;       ///< relative tolerance [-]; in (0, 0.1)
    double atol = 1e-9;       ///< absolute tolerance on the scaled unknowns [-]; > 0
    long max_steps = 200000;  ///< IDASetMaxNumSteps; >= 1
    int max_order = 5;        ///< BDF order limit (IDASetMaxOrd); in [1, 5]
};
void validate(const IdaOptions& o);

/// Solver statistics (IDAGet*), reported in the output.
struct IdaStats {
    long steps = 0;           ///< IDAGetNumSteps
    long residual_evals = 0;  ///< IDAGetNumResEvals (+ those of the difference-quotient Jacobian)
    long jacobian_evals =
        0;  ///< IDAGetNumJacEvals (direct solvers; with SPGMR the preconditioner setups, IDAGetNumPrecEvals)
    long linear_iters = 0;          ///< IDAGetNumLinIters (Krylov iterations; 0 for direct solvers)
    long nonlinear_iters = 0;       ///< IDAGetNumNonlinSolvIters
    long nonlinear_conv_fails = 0;  ///< IDAGetNumNonlinSolvConvFails
    long error_test_fails = 0;      ///< IDAGetNumErrTestFails
    int last_order = 0;             ///< IDAGetLastOrder
    double last_step = 0;           ///< IDAGetLastStep
};

class Context {
public:
    Context();
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    SUNContext get() const { return ctx_; }

private:
    SUNContext ctx_ = nullptr;
};

class Vector {
public:
    Vector(const Context& ctx, long n);
    ~Vector();
    Vector(const Vector&) = delete;
    Vector& operator=(const Vector&) = delete;
    N_Vector get() const { return v_; }
    double* data() const { return N_VGetArrayPointer(v_); }
    long size() const { return n_; }
    double& operator[](long i) { return data()[i]; }
    double operator[](long i) const { return data()[i]; }
    std::vector<double> copy() const { return {data(), data() + n_}; }

private:
    N_Vector v_ = nullptr;
    long n_ = 0;
};

/// A band (upper bandwidth mu = half_bandwidth, lower ml = lower_bandwidth, or mu when that is
/// negative) or dense matrix with its direct linear solver, or matrix-free SPGMR with left
/// preconditioning (Krylov dimension half_bandwidth; matrix() is null).
class LinearSystem {
public:
    enum class Kind { band, dense, spgmr };
    LinearSystem(const Context& ctx, const Vector& y, Kind kind, long half_bandwidth = 0, long lower_bandwidth = -1);
    ~LinearSystem();
    LinearSystem(const LinearSystem&) = delete;
    LinearSystem& operator=(const LinearSystem&) = delete;
    SUNMatrix matrix() const { return a_; }
    SUNLinearSolver solver() const { return ls_; }

private:
    SUNMatrix a_ = nullptr;
    SUNLinearSolver ls_ = nullptr;
};

/// Asked before every IDA step; true stops the integration there (a sweep's worker threads each
/// ask theirs, so a hook shared between threads must be thread-safe).
using StepHook = std::function<bool()>;

/// The IDA memory, with its last error message captured (IDASetErrHandlerFn).
class Ida {
public:
    /// `independent`: how messages name the independent variable, e.g. "t [s]" or "x [m]".
    Ida(const Context& ctx, std::string independent);
    ~Ida();
    Ida(const Ida&) = delete;
    Ida& operator=(const Ida&) = delete;
    void* get() const { return mem_; }
    /// Throws IdaError when flag < 0, naming `function`, the flag and `reached`.
    void check(int flag, const char* function, double reached) const;
    IdaStats stats() const;
    /// Integrates to tout step by step (IDA_ONE_STEP), asking `stop` (may be empty) before each
    /// step: the steps IDA_NORMAL takes, then y, y' interpolated at tout (IDAGetDky) and t = tout.
    /// Returns false when `stop` asked: t, y, y' are then those of the last step. `scale`: the
    /// independent variable's unit in messages (t [s] per scaled unit, say). More than
    /// `max_steps` steps on the way to tout fail as IDA_NORMAL fails (IDA_TOO_MUCH_WORK, which
    /// IDA itself counts per call, so one step at a time it never would). Throws IdaError.
    bool advance(double tout, double& t, N_Vector y, N_Vector yp, const StepHook& stop, double scale,
                 long max_steps) const;
    const std::string& last_message() const { return *message_; }

private:
    void* mem_ = nullptr;
    std::unique_ptr<std::string> message_;
    std::string independent_;
};

}  // namespace granvisc::solver1d
