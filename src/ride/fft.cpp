#include "ride/fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <new>

namespace chassis::ride::detail {
namespace {

// FFTW's planner is not thread-safe; executing a plan is.
std::mutex& PlannerMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::vector<std::complex<double>> RealForward(const std::vector<double>& x) {
  ForwardPlan plan(x.size());
  return plan.Execute(x);
}

std::vector<double> RealBackward(const std::vector<std::complex<double>>& X, std::size_t n) {
  const std::size_t m = n / 2 + 1;
  auto* in = fftw_alloc_complex(m);
  double* out = fftw_alloc_real(n);
  if (!in || !out) {
    fftw_free(in);
    fftw_free(out);
    throw std::bad_alloc();
  }
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
  }
  for (std::size_t k = 0; k < m; ++k) {
    const std::complex<double> v = k < X.size() ? X[k] : std::complex<double>();
    in[k][0] = v.real();
    in[k][1] = v.imag();
  }
  fftw_execute(plan);
  std::vector<double> result(out, out + n);
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(out);
  return result;
}

ForwardPlan::ForwardPlan(std::size_t n) : n_(n) {
  in_ = fftw_alloc_real(n);
  auto* out = fftw_alloc_complex(n / 2 + 1);
  if (!in_ || !out) {
    fftw_free(in_);
    fftw_free(out);
    throw std::bad_alloc();
  }
  out_ = out;
  std::lock_guard<std::mutex> lock(PlannerMutex());
  plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), in_, out, FFTW_ESTIMATE);
  result_.resize(n / 2 + 1);
}

ForwardPlan::~ForwardPlan() {
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  }
  fftw_free(in_);
  fftw_free(out_);
}

const std::vector<std::complex<double>>& ForwardPlan::Execute(const std::vector<double>& in) {
  std::copy_n(in.begin(), std::min(in.size(), n_), in_);
  if (in.size() < n_) std::fill(in_ + in.size(), in_ + n_, 0.0);
  fftw_execute(static_cast<fftw_plan>(plan_));
  auto* out = static_cast<fftw_complex*>(out_);
  for (std::size_t k = 0; k < result_.size(); ++k) result_[k] = {out[k][0], out[k][1]};
  return result_;
}

}  // namespace chassis::ride::detail
