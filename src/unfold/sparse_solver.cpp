#include "unfold/sparse_solver.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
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
  SparseMatrix lower;     ///< the lower triangle, compressed
  std::vector<int> slot;  ///< entry k of analyze -> index into lower.valuePtr()
#ifdef QC_HAVE_CHOLMOD
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> solver;
#else
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> solver;
#endif
  bool analyzed = false, factorized = false;
};

SpdSolver::SpdSolver() : impl_(std::make_unique<Impl>()) {
#ifdef QC_HAVE_CHOLMOD
  // Simplicial LLᵀ: the supernodal path runs on BLAS, and with Debian's reference BLAS it was
  // 1.5–2× slower on these matrices (docs/unfold.md). One AMD ordering: METIS or nested
  // dissection cost 10–20× more to compute than they save in one factorisation of a flat piece.
  impl_->solver.setMode(Eigen::CholmodSimplicialLLt);
  cholmod_common& c = impl_->solver.cholmod();
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_AMD;
  // A matrix that is not positive definite is reported through info() and handled by the
  // caller; CHOLMOD's own warning on stderr would only confuse users.
  c.print = 0;
#endif
}

SpdSolver::~SpdSolver() = default;

void SpdSolver::analyze(int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  QC_CHECK(rows.size() == cols.size(), "one row and one column per entry");
  Impl& m = *impl_;
  const std::size_t count = rows.size();
  // Compressed columns of the lower triangle, built directly: bucket the entries by column,
  // sort each column's rows, merge repeats, and remember where every entry went.
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < count; ++k) {
    const int r = std::max(rows[k], cols[k]), c = std::min(rows[k], cols[k]);
    QC_CHECK(c >= 0 && r < n, "entry inside the matrix");
    ++start[c + 1];
  }
  for (int c = 0; c < n; ++c) start[c + 1] += start[c];
  std::vector<std::pair<int, int>> bucket(count);  // (row, entry) by column
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < count; ++k) {
      const int r = std::max(rows[k], cols[k]), c = std::min(rows[k], cols[k]);
      bucket[fill[c]++] = {r, static_cast<int>(k)};
    }
  }
  m.slot.resize(count);
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0), inner;
  inner.reserve(count);
  for (int c = 0; c < n; ++c) {
    std::sort(bucket.begin() + start[c], bucket.begin() + start[c + 1]);
    for (int s = start[c]; s < start[c + 1]; ++s) {
      if (s == start[c] || bucket[s].first != bucket[s - 1].first) inner.push_back(bucket[s].first);
      m.slot[bucket[s].second] = static_cast<int>(inner.size()) - 1;
    }
    outer[c + 1] = static_cast<int>(inner.size());
  }
  m.lower = SparseMatrix(n, n);
  m.lower.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), m.lower.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), m.lower.innerIndexPtr());
  std::fill(m.lower.valuePtr(), m.lower.valuePtr() + inner.size(), 0.0);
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

void solve_sparse_lu(int n, const Triplets& entries, std::vector<double>& rhs, int columns) {
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(entries.values.size());
  for (std::size_t k = 0; k < entries.values.size(); ++k)
    t.emplace_back(entries.rows[k], entries.cols[k], entries.values[k]);
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success)
    throw SolverError("sparse solver: the matrix is singular (size " + std::to_string(n) + ")");
  for (int c = 0; c < columns; ++c) {
    Eigen::Map<Eigen::VectorXd> b(rhs.data() + static_cast<std::ptrdiff_t>(c) * n, n);
    const Eigen::VectorXd x = lu.solve(b);
    if (lu.info() != Eigen::Success) throw SolverError("sparse solver: solve failed");
    b = x;
  }
}

}  // namespace qc::unfold_detail
