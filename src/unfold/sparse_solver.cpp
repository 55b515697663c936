#include "unfold/sparse_solver.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <string>

#include "core/errors.h"

#ifdef QC_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace qc::unfold_detail {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct SpdSolver::Impl {
  SparseMatrix lower;         ///< the lower triangle, compressed
  std::vector<int> slot;      ///< entry k of analyze -> index into lower.valuePtr()
#ifdef QC_HAVE_CHOLMOD
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> solver;
#else
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> solver;
#endif
  bool analyzed = false, factorized = false;
};

SpdSolver::SpdSolver() : impl_(std::make_unique<Impl>()) {
#ifdef QC_HAVE_CHOLMOD
  // Let CHOLMOD pick simplicial or supernodal; one AMD ordering (no METIS trials, which cost
  // more than they save on the planar-graph matrices of a flat piece).
  cholmod_common& c = impl_->solver.cholmod();
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_AMD;
  c.postorder = 1;
#endif
}

SpdSolver::~SpdSolver() = default;

void SpdSolver::analyze(int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  QC_CHECK(rows.size() == cols.size(), "one row and one column per entry");
  Impl& m = *impl_;
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int r = std::max(rows[k], cols[k]), c = std::min(rows[k], cols[k]);
    QC_CHECK(c >= 0 && r < n, "entry inside the matrix");
    t.emplace_back(r, c, 0.0);
  }
  m.lower.resize(n, n);
  m.lower.setFromTriplets(t.begin(), t.end());
  m.lower.makeCompressed();
  // Where each entry landed: its row within its column's sorted row indices.
  m.slot.resize(rows.size());
  const int* outer = m.lower.outerIndexPtr();
  const int* inner = m.lower.innerIndexPtr();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int r = std::max(rows[k], cols[k]), c = std::min(rows[k], cols[k]);
    const int* at = std::lower_bound(inner + outer[c], inner + outer[c + 1], r);
    m.slot[k] = static_cast<int>(at - inner);
  }
  m.solver.analyzePattern(m.lower);
  if (m.solver.info() != Eigen::Success) throw SolverError("sparse solver: analysis failed");
  m.analyzed = true;
  m.factorized = false;
}

void SpdSolver::factorize(const std::vector<double>& values) {
  Impl& m = *impl_;
  QC_CHECK(m.analyzed, "analyze before factorize");
  QC_CHECK(values.size() == m.slot.size(), "one value per analysed entry");
  double* v = m.lower.valuePtr();
  std::fill(v, v + m.lower.nonZeros(), 0.0);
  for (std::size_t k = 0; k < values.size(); ++k) v[m.slot[k]] += values[k];
  m.solver.factorize(m.lower);
  if (m.solver.info() != Eigen::Success)
    throw SolverError("sparse solver: the matrix is not positive definite (size " +
                      std::to_string(m.lower.rows()) + ")");
  m.factorized = true;
}

void SpdSolver::compute(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                        const std::vector<double>& values) {
  analyze(n, rows, cols);
  factorize(values);
}

void SpdSolver::solve(std::vector<double>& rhs, int columns) const {
  const Impl& m = *impl_;
  QC_CHECK(m.factorized, "factorize before solve");
  const Eigen::Index n = m.lower.rows();
  QC_CHECK(static_cast<Eigen::Index>(rhs.size()) == n * columns, "n values per right-hand side");
  if (n == 0) return;
  Eigen::Map<Eigen::MatrixXd> b(rhs.data(), n, columns);
  Eigen::MatrixXd x = m.solver.solve(b);
  if (m.solver.info() != Eigen::Success) throw SolverError("sparse solver: solve failed");
  b = x;
}

int SpdSolver::size() const { return static_cast<int>(impl_->lower.rows()); }

const char* SpdSolver::backend() {
#ifdef QC_HAVE_CHOLMOD
  return "CHOLMOD";
#else
  return "SimplicialLDLT";
#endif
}

}  // namespace qc::unfold_detail
