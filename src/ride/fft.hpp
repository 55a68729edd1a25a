#pragma once
// Private: the two real FFTs the ride domain needs, over FFTW 3. FFTW stays out of the public headers.
// Conventions are FFTW's (unnormalised): forward X_k = sum_j x_j e^(-2 pi i j k / N), k = 0..N/2; backward
// x_j = X_0 + 2 Re sum_{k=1}^{N/2-1} X_k e^(2 pi i j k / N) + X_{N/2} (-1)^j for even N.

#include <complex>
#include <vector>

namespace chassis::ride::detail {

/// Forward real-to-complex transform of x (N samples) into N/2 + 1 coefficients.
std::vector<std::complex<double>> RealForward(const std::vector<double>& x);

/// Backward complex-to-real transform of N/2 + 1 Hermitian coefficients into N real samples (unnormalised).
std::vector<double> RealBackward(const std::vector<std::complex<double>>& X, std::size_t n);

/// A reusable forward plan for many transforms of one length (Welch averaging).
class ForwardPlan {
 public:
  explicit ForwardPlan(std::size_t n);
  ~ForwardPlan();
  ForwardPlan(const ForwardPlan&) = delete;
  ForwardPlan& operator=(const ForwardPlan&) = delete;
  /// Transforms `in` (n samples); the result stays valid until the next call.
  const std::vector<std::complex<double>>& Execute(const std::vector<double>& in);

 private:
  std::size_t n_;
  double* in_;
  void* out_;  // fftw_complex*
  void* plan_; // fftw_plan
  std::vector<std::complex<double>> result_;
};

}  // namespace chassis::ride::detail
