#pragma once
/// \file sparse_solver.h
/// Internal to src/unfold: a sparse symmetric positive definite solver behind plain types.
/// CHOLMOD (SuiteSparse) through Eigen's CholmodSupport when the build found it, else
/// Eigen::SimplicialLDLT. Eigen stays in sparse_solver.cpp.

#include <memory>
#include <vector>

namespace qc::unfold_detail {

/// Factorises A = Aᵀ > 0 once and solves with it many times. The pattern is given once
/// (`analyze`, which also computes the fill-reducing ordering); `factorize` may then be called
/// again with new values on the same pattern, reusing the symbolic analysis.
class SpdSolver {
 public:
  SpdSolver();
  ~SpdSolver();
  SpdSolver(const SpdSolver&) = delete;
  SpdSolver& operator=(const SpdSolver&) = delete;

  /// n unknowns; entry k of the matrix is at (rows[k], cols[k]). Only one triangle is read: an
  /// entry above the diagonal is taken as its mirror image. Repeated positions are summed.
  void analyze(int n, const std::vector<int>& rows, const std::vector<int>& cols);
  /// Numeric factorisation with values[k] belonging to entry k of `analyze`.
  /// Throws SolverError if the matrix is not positive definite.
  void factorize(const std::vector<double>& values);
  /// analyze + factorize with (row, col, value) entries.
  void compute(int n, const std::vector<int>& rows, const std::vector<int>& cols,
               const std::vector<double>& values);
  /// Solves A X = B in place: `rhs` holds `columns` right-hand sides of n values each, one after
  /// the other.
  void solve(std::vector<double>& rhs, int columns = 1) const;

  int size() const;
  /// "CHOLMOD" or "SimplicialLDLT".
  static const char* backend();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Assembles the (row, col, value) entries of a symmetric matrix, one triangle of it.
struct Triplets {
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
  void reserve(std::size_t n) {
    rows.reserve(n);
    cols.reserve(n);
    values.reserve(n);
  }
};

/// Solves the square system A X = B once for a matrix that need not be symmetric (Eigen's
/// SparseLU with a COLAMD ordering). `entries` holds every entry (repeated positions summed);
/// `rhs` holds `columns` right-hand sides of n values each and is overwritten with X.
/// Throws SolverError if A is singular.
void solve_sparse_lu(int n, const Triplets& entries, std::vector<double>& rhs, int columns = 1);

}  // namespace qc::unfold_detail
