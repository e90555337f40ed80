// FastICA (Hyvarinen 1999), symmetric ("parallel") form with g = tanh, as
// sklearn's FastICA defaults, on top of PCA whitening. Written here in Eigen
// because no installed library offers it in C++ (IT++ is not a dependency).
// Used by `star-rt train basis` to learn AIM's basis from game frames.
#pragma once
#include <cstdint>

#include <Eigen/Dense>

#include "core/status.h"

namespace star::vision {

struct IcaParams {
  double variance_kept = 0.95;  // keep the fewest principal components explaining this share
  int max_components = 32;      // ... but no more than this
  int max_iter = 200;
  double tol = 1e-4;            // stop when every |<w_new, w_old>| is within tol of 1
  uint64_t seed = 1;            // the random start of W
};

struct IcaResult {
  Eigen::MatrixXd filters;   // K x D unmixing filters for raw (uncentred) samples: s = filters * x (+ const)
  Eigen::MatrixXd whitening; // K x D: z = whitening * (x - mean)
  Eigen::MatrixXd unmixing;  // K x K: W, rows orthonormal
  Eigen::VectorXd mean;      // D
  double variance_kept = 0;  // actual share kept by the K components
  int iterations = 0;
  bool converged = false;
};

// `samples`: N x D, one sample per row (N > D). Fails on too few samples or
// data without variance.
Result<IcaResult> fast_ica(const Eigen::MatrixXd& samples, const IcaParams& params);

}  // namespace star::vision
