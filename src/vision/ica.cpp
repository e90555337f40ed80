#include "vision/ica.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/rng.h"

namespace star::vision {

namespace {
// W <- (W W^T)^{-1/2} W: the symmetric decorrelation that keeps the rows
// orthonormal without favouring any of them.
Eigen::MatrixXd decorrelate(const Eigen::MatrixXd& w) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(w * w.transpose());
  const Eigen::VectorXd inv_sqrt = es.eigenvalues().cwiseMax(1e-12).cwiseSqrt().cwiseInverse();
  return es.eigenvectors() * inv_sqrt.asDiagonal() * es.eigenvectors().transpose() * w;
}
}  // namespace

Result<IcaResult> fast_ica(const Eigen::MatrixXd& x, const IcaParams& p) {
  const long n = x.rows(), d = x.cols();
  if (d < 1 || n <= d)
    return Status::error("fast_ica: " + std::to_string(n) + " samples of dimension " + std::to_string(d) +
                         " (expected more samples than dimensions)");
  IcaResult r;
  r.mean = x.colwise().mean().transpose();
  const Eigen::MatrixXd xc = x.rowwise() - r.mean.transpose();
  const Eigen::MatrixXd cov = (xc.transpose() * xc) / static_cast<double>(n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
  // Eigen sorts ascending; walk from the largest.
  const Eigen::VectorXd ev = es.eigenvalues();
  const double total = ev.cwiseMax(0.0).sum();
  if (!(total > 1e-12)) return Status::error("fast_ica: samples have no variance (expected varied patches)");
  int k = 0;
  double kept = 0;
  const int cap = std::max(1, std::min<int>(p.max_components, static_cast<int>(d)));
  while (k < cap && kept < p.variance_kept * total) {
    const double e = ev(d - 1 - k);
    if (e <= 1e-12 * total) break;  // the rest is numerical noise
    kept += e;
    ++k;
  }
  r.variance_kept = kept / total;
  Eigen::MatrixXd v(k, d);  // whitening: rows e_i^T / sqrt(lambda_i)
  for (int i = 0; i < k; ++i) v.row(i) = es.eigenvectors().col(d - 1 - i).transpose() / std::sqrt(ev(d - 1 - i));
  r.whitening = v;
  const Eigen::MatrixXd z = v * xc.transpose();  // k x n, identity covariance

  Rng rng(p.seed);
  Eigen::MatrixXd w(k, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) w(i, j) = rng.normal();
  w = decorrelate(w);
  Eigen::MatrixXd g(k, n);
  for (r.iterations = 1; r.iterations <= p.max_iter; ++r.iterations) {
    g.noalias() = w * z;
    Eigen::VectorXd gp_mean(k);
    for (int i = 0; i < k; ++i) {
      double acc = 0;
      for (long j = 0; j < n; ++j) {
        const double t = std::tanh(g(i, j));
        g(i, j) = t;
        acc += 1.0 - t * t;
      }
      gp_mean(i) = acc / static_cast<double>(n);
    }
    // w <- E[z g(w^T z)] - E[g'(w^T z)] w, every row at once
    Eigen::MatrixXd w_new = (g * z.transpose()) / static_cast<double>(n) - gp_mean.asDiagonal() * w;
    w_new = decorrelate(w_new);
    const double lim = ((w_new * w.transpose()).diagonal().cwiseAbs().array() - 1.0).abs().maxCoeff();
    w = w_new;
    if (lim < p.tol) { r.converged = true; break; }
  }
  r.iterations = std::min(r.iterations, p.max_iter);
  r.unmixing = w;
  r.filters = w * v;
  return r;
}

}  // namespace star::vision
