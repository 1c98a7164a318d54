#pragma once
/// @file
/// The running-instability criterion of the simplified measuring method of EN 14363 (2005, 2016;
/// UIC 518), on a bogie frame's lateral acceleration ÿ⁺ (m/s²) sampled at fs (Hz) at speed V (m/s):
///   1. f0, the instability frequency: the frequency of the largest amplitude (amplitude_spectrum,
///      spectral.hpp) of ÿ⁺ between 1 and 20 Hz;
///   2. ÿ⁺ band-passed to f0 ± 2 Hz (zero phase: the bins outside the band of its FFT zeroed);
///   3. its r.m.s. over a window of 100 m of track, slid by 10 m;
///   4. the run is unstable where the largest sliding r.m.s. exceeds
///          (ÿ⁺_s)lim = (12 − m⁺/5) / 2  m/s²,   m⁺ the bogie's mass in tonnes.
/// Sources (docs/stability.md): the f0 ± 2 Hz band-pass and the sliding r.m.s. as the standard's
/// instability quantities (the UIC 518 / EN 14363 assessment table of the GENSYS course notes); the
/// 100 m window, the 10 m step, the limit and the spectral definition of f0 as the engineering
/// literature quotes the standard, whose text we could not check (stated beside the results).
/// The normal measuring method takes the same steps on a wheelset's track shift force ΣY (N) against
/// half Prud'homme's limit (InstabilityAccumulator::against; docs/running-safety.md).
///
/// A run computes it as the samples come (InstabilityAccumulator), keeping ÿ⁺ resampled instead of
/// the record at its own rate fs: low-passed by a linear-phase FIR (a Kaiser-windowed sinc for
/// 160 dB: gain within 10⁻⁸ of 1 up to 22 Hz, the band-pass's highest edge, and below 10⁻⁸ from
/// fs' − 22 Hz, whatever would fold onto 0 … 22 Hz; centred taps, the record taken as periodic at its
/// ends as the band-pass takes it) and taken every D-th sample: D the largest divisor of the record's
/// length from ⌊fs/250 Hz⌋/2 to ⌊fs/250 Hz⌋ (fs' = fs/D from 250 to 1000 Hz), so that the kept
/// record spans the record's period and keeps the FFT's lines; ⌊fs/250 Hz⌋ if none divides it (the
/// lines then move by less than D/n of their frequency). Steps 1 and 2 apply to that record at fs';
/// step 3 to the record's own windows, of lround(100 m/V · fs) samples
/// every lround(10 m/V · fs), the band-passed values between the kept ones interpolated (degree 7
/// through the 8 nearest). The figures are the record's to about 10⁻⁷ (docs/stability.md); below
/// 500 Hz, D = 1: the record itself, the same bits. The memory kept is 8 bytes per 1/fs' (2 to 8 kB
/// per second of record), 10 to 40 times less than the record's.

#include <cstddef>
#include <span>
#include <vector>

namespace hstdyn::analysis {

struct InstabilityCheck {
  bool evaluated = false;     ///< the record holds at least one 100 m window
  double f0 = 0;              ///< Hz
  double max_sliding_rms = 0; ///< m/s² (the signal's unit)
  double at_time = 0;         ///< start of the window with the largest r.m.s., s from the record's start
  double limit = 0;           ///< m/s² (the signal's unit)
  bool unstable = false;
};

/// The criterion on `lateral_acceleration` (by InstabilityAccumulator).
/// @throws std::invalid_argument for fs, speed or mass ≤ 0.
InstabilityCheck en14363_instability(std::span<const double> lateral_acceleration, double fs, double speed,
                                     double bogie_mass_kg);

/// x band-passed to [lo, hi] Hz by zeroing the FFT bins outside it (zero phase, the record's length).
std::vector<double> fft_band_pass(std::span<const double> x, double fs, double lo, double hi);

/// en14363_instability one sample at a time, on the record resampled at fs' as above.
class InstabilityAccumulator {
 public:
  /// `samples`: the record's length if known (its resampled values are reserved at once).
  /// @throws std::invalid_argument for fs, speed or mass ≤ 0.
  InstabilityAccumulator(double fs, double speed, double bogie_mass_kg, std::size_t samples = 0);
  /// Steps 1 to 3 on another signal, judged against `limit` in its unit (the normal measuring
  /// method's on a wheelset's ΣY, N). @throws std::invalid_argument for fs, speed or limit ≤ 0.
  static InstabilityAccumulator against(double limit, double fs, double speed, std::size_t samples = 0);
  void add(double lateral_acceleration) {
    // Most samples only enter the ring: past the record's first 2h + 1, no resampled value due.
    if (!finished_ && d_ > 1 && head_.size() > 2 * h_ && next_ * d_ + h_ > n_) {
      ring_[slot_] = lateral_acceleration;
      if (++slot_ == ring_.size()) slot_ = 0;
      ++n_;
      return;
    }
    add_slow(lateral_acceleration);
  }
  /// The criterion on the samples added, once.
  InstabilityCheck finish();
  /// D: every D-th sample of the low-passed record is kept, at fs' = fs/D.
  std::size_t step() const { return d_; }

 private:
  void add_slow(double a);
  double input(std::size_t j) const;
  void resample(std::size_t m);
  void resample_inside(std::size_t m);
  double fs_, speed_, limit_;
  std::size_t d_ = 1, h_ = 0;  // the step D, the taps' half length
  std::vector<double> taps_;   // 2h + 1, centred
  std::vector<double> head_;   // the first 2h + 1 inputs
  std::vector<double> ring_;   // the last inputs, sample j at j % size
  std::size_t n_ = 0, next_ = 0, slot_ = 0;  // slot_: where input n_ goes in the ring
  std::vector<double> kept_;   // ÿ⁺ at fs'
  bool finished_ = false;
};

}  // namespace hstdyn::analysis
