// Zero-lag Butterworth smoothing of PGD trials; see smoothing.h.
// S. Butterworth, "On the theory of filter amplifiers", Wireless Engineer 7,
// 536-541, 1930; forward-backward filtering as in F. Gustafsson,
// "Determining the initial states in forward-backward filtering", IEEE
// Trans. Signal Processing 44, 988-992, 1996, with the padding and initial
// states of scipy.signal.filtfilt (odd extension, lfilter_zi).
#include "vakhum/kinematics/smoothing.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <variant>

#include "vakhum/geometry/quaternion.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

/// b = (b0, b1, b2), a = (1, a1, a2) of scipy.signal.butter(2, Wn), Wn the
/// cut-off as a fraction of the Nyquist frequency: the analogue prototype
/// s^2 + sqrt(2) s + 1 mapped by the bilinear transform with the cut-off
/// prewarped, K = tan(pi Wn / 2).
struct SecondOrderFilter {
  std::array<double, 3> b;
  std::array<double, 3> a;
};

SecondOrderFilter butterworth_low_pass(double normalised_cutoff) {
  const double k = std::tan(pi * normalised_cutoff / 2.0);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  const double b0 = k * k * norm;
  return {{b0, 2.0 * b0, b0}, {1.0, 2.0 * (k * k - 1.0) * norm, (1.0 - std::sqrt(2.0) * k + k * k) * norm}};
}

/// scipy.signal.lfilter_zi: the state of the transposed direct form II
/// after an infinitely long unit step, (I - A) z = B with A the transposed
/// companion matrix of a and B = b[1:] - a[1:] b0.
std::array<double, 2> step_steady_state(const SecondOrderFilter& f) {
  const double b1 = f.b[1] - f.a[1] * f.b[0];
  const double b2 = f.b[2] - f.a[2] * f.b[0];
  const double z0 = (b1 + b2) / (1.0 + f.a[1] + f.a[2]);
  return {z0, b2 - f.a[2] * z0};
}

/// scipy.signal.lfilter(b, a, x, zi=zi * x[0]) in place (transposed direct form II).
void filter_in_place(const SecondOrderFilter& f, const std::array<double, 2>& zi, std::vector<double>& x) {
  double z0 = zi[0] * x.front();
  double z1 = zi[1] * x.front();
  for (double& value : x) {
    const double in = value;
    const double out = f.b[0] * in + z0;
    z0 = f.b[1] * in - f.a[1] * out + z1;
    z1 = f.b[2] * in - f.a[2] * out;
    value = out;
  }
}

void check_filter_arguments(std::size_t samples, double cutoff_hz, double sample_rate_hz) {
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
    throw InputError("Butterworth filter: the sample rate must be a positive number of Hz, not " +
                     format_shortest(sample_rate_hz));
  }
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < sample_rate_hz / 2.0)) {
    throw InputError("Butterworth filter: the cut-off must be above 0 and below the Nyquist frequency " +
                     format_shortest(sample_rate_hz / 2.0) + " Hz (sample rate " + format_shortest(sample_rate_hz) +
                     " Hz), not " + format_shortest(cutoff_hz) + " Hz");
  }
  if (samples < butterworth_min_samples) {
    throw InputError("Butterworth filter: " + std::to_string(samples) + " samples; forward-backward filtering pads " +
                     std::to_string(butterworth_padding) + " samples at each end and needs at least " +
                     std::to_string(butterworth_min_samples));
  }
}

/// One column of a DOF record (6 numbers a row).
std::vector<double> column(const std::vector<double>& rows, std::size_t c) {
  std::vector<double> values(rows.size() / 6);
  for (std::size_t n = 0; n < values.size(); ++n) values[n] = rows[6 * n + c];
  return values;
}

void smooth_dof(DofRecord& dof, double cutoff_hz) {
  const std::size_t frames = dof.frame_count();
  const std::string where = "!DOF" + dof.segment + ": ";
  if (!(dof.interval > 0.0)) {
    throw InputError(where + "the interval between frames is " + format_shortest(dof.interval) +
                     " s; smoothing needs a positive interval (the sample rate is 1 / interval)");
  }
  const double sample_rate = 1.0 / dof.interval;
  try {
    check_filter_arguments(frames, cutoff_hz, sample_rate);
  } catch (const InputError& error) {
    throw InputError(where + std::to_string(frames) + " frames at " + format_shortest(sample_rate) + " Hz: " +
                     error.what());
  }

  // Translations (columns 3-5, mm) directly.
  for (std::size_t c = 3; c < 6; ++c) {
    const std::vector<double> smooth = butterworth_filtfilt(column(dof.rows, c), cutoff_hz, sample_rate);
    for (std::size_t n = 0; n < frames; ++n) dof.rows[6 * n + c] = smooth[n];
  }

  // Rotations (columns 0-2, degrees) through a continuous quaternion sequence.
  std::array<std::vector<double>, 4> q;
  for (auto& component : q) component.resize(frames);
  Eigen::Vector4d previous = Eigen::Vector4d::Zero();
  for (std::size_t n = 0; n < frames; ++n) {
    const Eigen::Vector3d theta(degrees_to_radians(dof.rows[6 * n]), degrees_to_radians(dof.rows[6 * n + 1]),
                                degrees_to_radians(dof.rows[6 * n + 2]));
    Eigen::Vector4d quaternion = quaternion_from_matrix(rotation_matrix_from_vector(theta));
    if (quaternion.dot(previous) < 0.0) quaternion = -quaternion;  // same rotation, no jump
    previous = quaternion;
    for (int i = 0; i < 4; ++i) q[static_cast<std::size_t>(i)][n] = quaternion[i];
  }
  for (auto& component : q) component = butterworth_filtfilt(component, cutoff_hz, sample_rate);
  for (std::size_t n = 0; n < frames; ++n) {
    const Eigen::Vector4d quaternion(q[0][n], q[1][n], q[2][n], q[3][n]);  // normalised by matrix_from_quaternion
    const Eigen::Vector3d theta = rotation_vector_from_matrix(matrix_from_quaternion(quaternion));
    for (int i = 0; i < 3; ++i) dof.rows[6 * n + static_cast<std::size_t>(i)] = radians_to_degrees(theta[i]);
  }
}

}  // namespace

std::vector<double> butterworth_filtfilt(const std::vector<double>& x, double cutoff_hz, double sample_rate_hz) {
  check_filter_arguments(x.size(), cutoff_hz, sample_rate_hz);
  const SecondOrderFilter f = butterworth_low_pass(cutoff_hz / (sample_rate_hz / 2.0));
  const std::array<double, 2> zi = step_steady_state(f);

  // Odd extension by `butterworth_padding` samples at each end.
  const std::size_t n = x.size();
  const std::size_t pad = butterworth_padding;
  std::vector<double> y(n + 2 * pad);
  for (std::size_t k = 1; k <= pad; ++k) {
    y[pad - k] = 2.0 * x.front() - x[k];
    y[pad + n - 1 + k] = 2.0 * x.back() - x[n - 1 - k];
  }
  std::copy(x.begin(), x.end(), y.begin() + static_cast<std::ptrdiff_t>(pad));

  filter_in_place(f, zi, y);  // forward
  std::reverse(y.begin(), y.end());
  filter_in_place(f, zi, y);  // backward
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

Trial smooth_trial(const Trial& trial, double cutoff_hz) {
  Trial smoothed = trial;
  for (PgdRecord& record : smoothed.records) {
    if (auto* dof = std::get_if<DofRecord>(&record)) smooth_dof(*dof, cutoff_hz);
  }
  return smoothed;
}

}  // namespace vakhum
