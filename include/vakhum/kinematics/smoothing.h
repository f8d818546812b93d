#pragma once
// Smoothing of a PGD trial (the "sm" simulations of vakhum_simulation): a
// zero-lag Butterworth low-pass filter run forward and backward over every
// DOF record (guide §6.3: the rows are the six degrees of freedom of each
// segment's technical frame at each frame).
//
// The filter is scipy.signal.filtfilt(b, a, x) with
// b, a = scipy.signal.butter(2, cutoff / (sample_rate / 2)) and scipy's
// default padding, so that results can be checked against it:
//   - order 2, bilinear transform with the cut-off prewarped;
//   - the series is extended at each end by an odd reflection of
//     padlen = 3 * max(len(a), len(b)) = 9 samples
//     (x_-k = 2 x_0 - x_k, x_{N-1+k} = 2 x_{N-1} - x_{N-1-k}, k = 1..9);
//   - each pass starts from the steady state of a step (scipy's lfilter_zi)
//     scaled by the first sample of that pass;
//   - the padding is cut off again.
// A series needs at least padlen + 1 = 10 samples.
//
// Rotations: a DOF row's rotation vector (degrees, angle in [0, 180]) jumps
// from +180 deg u to -180 deg u when the segment turns past a half turn, so
// its components cannot be filtered as they are. Each row is turned into a
// unit quaternion, the sequence is made continuous (a quaternion whose dot
// product with the previous one is negative is negated: same rotation),
// the four components are filtered with the same filter, renormalised, and
// turned back into rotation vectors in degrees with angle in [0, 180], so
// the result is a valid PGD trial again. Translations are filtered as they are.

#include <cstddef>
#include <vector>

#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// Padding of each end of the series, in samples: 3 * max(len(a), len(b))
/// for the 3 coefficients of an order-2 filter (scipy's default padlen).
constexpr std::size_t butterworth_padding = 9;

/// The fewest samples butterworth_filtfilt accepts: padding + 1.
constexpr std::size_t butterworth_min_samples = butterworth_padding + 1;

/// Zero-lag order-2 Butterworth low-pass of a uniformly sampled series:
/// scipy.signal.filtfilt(*scipy.signal.butter(2, cutoff_hz / (sample_rate_hz / 2)), x).
/// InputError if sample_rate_hz is not positive, cutoff_hz is not in
/// (0, sample_rate_hz / 2), or x has fewer than butterworth_min_samples values.
/// @return #x filtered values
std::vector<double> butterworth_filtfilt(const std::vector<double>& x, double cutoff_hz, double sample_rate_hz);

/// The same trial with every DOF record's rows low-pass filtered at
/// `cutoff_hz` (translations directly, rotations through continuous
/// quaternions, see above); every other record and field is kept. The
/// sample rate of each record is 1 / its interval. InputError naming the
/// segment if a DOF record has a non-positive interval, fewer than
/// butterworth_min_samples frames, or a cut-off at or above its Nyquist frequency.
Trial smooth_trial(const Trial& trial, double cutoff_hz);

}  // namespace vakhum
