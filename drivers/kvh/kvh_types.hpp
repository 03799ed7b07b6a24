// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 binary output: message types and configuration.
// Source: KVH 1775 IMU ICD 56-0298 Rev B, tables 5-7..5-9 (see shared docs/protocols.md).
// Wire layout (all big-endian, IEEE-754 float32):
//   A (36 B): FE 81 FF 55 | gyro xyz | accel xyz | status u8 | seq u8 | temp i16 | CRC u32
//   B (40 B): FE 81 FF 56 | gyro xyz | accel xyz | time u32 us | status | seq | temp | CRC
//   C (38 B): FE 81 FF 57 | gyro xyz | accel xyz | aux f32 (seq%4: 0 temp, 1-3 mag XYZ gauss)
//             | status | seq | CRC
//   BIT: FE 81 00 AA (11 B, sum-mod-256 checksum in the last byte), FE 81 00 AB (13 B).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "drivers/common/reject_counters.hpp"
#include "drivers/common/rx_chunk.hpp"

namespace drivers::kvh {

enum class KvhFormat : std::uint8_t { A, B, C };

/// =ANGFMT / =ROTFMT: delta angle per sample or angular rate.
enum class KvhGyroMode : std::uint8_t { delta, rate };
/// =ANGUNITS / =ROTUNITS.
enum class KvhAngleUnit : std::uint8_t { rad, deg };
/// Accelerometer output: specific force in g, or delta velocity in m/s per sample.
enum class KvhAccelMode : std::uint8_t { g, delta_velocity_mps };

/// Standard gravity used for the g -> m/s^2 conversion (the value KVH's "g" is
/// assumed to mean; local gravity is the navigation core's business).
inline constexpr double kStandardGravity_mps2 = 9.80665;

inline constexpr std::size_t kKvhLenA = 36;
inline constexpr std::size_t kKvhLenB = 40;
inline constexpr std::size_t kKvhLenC = 38;
inline constexpr std::size_t kKvhLenBitAA = 11;
inline constexpr std::size_t kKvhLenBitAB = 13;
inline constexpr std::size_t kKvhMaxFrameLen = 40;
inline constexpr std::uint8_t kKvhStatusAllGood = 0x77;

constexpr std::size_t kvh_frame_len(KvhFormat f) {
  return f == KvhFormat::A ? kKvhLenA : f == KvhFormat::B ? kKvhLenB : kKvhLenC;
}

/// Decoder configuration. The defaults are *unconfirmed*: the sensor's own
/// =ANGFMT/=ANGUNITS/=DR settings must be copied here from the unit's config.
struct KvhConfig {
  KvhFormat format = KvhFormat::A;
  KvhGyroMode gyro_mode = KvhGyroMode::delta;       // unconfirmed default
  KvhAngleUnit angle_unit = KvhAngleUnit::rad;      // unconfirmed default
  KvhAccelMode accel_mode = KvhAccelMode::g;        // unconfirmed default
  double data_rate_hz = 1000.0;  // =DR; nominal, only to turn rates into increments
  // Plausibility limits, far above the 1750's +-490 deg/s and +-10 g ranges.
  double max_rate_radps = 30.0;
  double max_accel_mps2 = 100.0 * kStandardGravity_mps2;
  // The AB message's checksum rule is not documented; assume AA's rule only if asked.
  bool verify_bit_ab_checksum = false;
};

/// One data frame exactly as sent (after big-endian decoding), in sensor units.
struct KvhRawFrame {
  KvhFormat format = KvhFormat::A;
  std::array<float, 3> gyro{};   // rad|deg, per sample|per second (config)
  std::array<float, 3> accel{};  // g or m/s per sample (config)
  std::uint8_t status = kKvhStatusAllGood;
  std::uint8_t seq = 0;              // 0..127
  std::int16_t temperature = 0;      // A, B: unit per =TEMPUNITS
  std::uint32_t timestamp_us = 0;    // B only: sensor clock
  float aux = 0.0f;                  // C only: meaning by seq % 4
};

/// A data sample in SI units, as increments over one (nominal) sample period.
struct KvhSample {
  MonoTimeNs t_rx_ns = 0;  // CLOCK_MONOTONIC stamp of the chunk that completed the frame
  KvhRawFrame raw;
  std::array<double, 3> dtheta_rad{};  // 0 where the axis is invalid
  std::array<double, 3> dv_mps{};      // 0 where the axis is invalid
  std::array<bool, 3> gyro_valid{};
  std::array<bool, 3> accel_valid{};
  double dt_nominal_s = 0.0;    // period used to integrate rates (1 / data_rate_hz)
  std::uint32_t lost_before = 0;  // samples missing since the previous delivered one
  bool has_temperature = false;
  double temperature = 0.0;     // =TEMPUNITS unit (A/B int16, C aux at seq%4==0)
  int mag_axis = -1;            // C: 0..2 when aux carries a magnetometer axis
  double mag_gauss = 0.0;
};

enum class KvhBitKind : std::uint8_t { aa, ab };

/// Built-in-test message, reported but never treated as data.
struct KvhBitMessage {
  MonoTimeNs t_rx_ns = 0;
  KvhBitKind kind = KvhBitKind::aa;
  std::uint8_t length = 0;
  std::array<std::uint8_t, kKvhLenBitAB> bytes{};
};

/// What KvhParser::message() holds after a good step (monostate before the first).
using KvhMessage = std::variant<std::monostate, KvhSample, KvhBitMessage>;

/// Counters of one parser. Reasons (drivers/common RejectReason) as used here:
/// garbage (bytes without a header, once per run), bad_checksum (CRC-32 or BIT
/// sum), bad_length (a frame cut by the end of the stream), malformed (sequence
/// byte > 127), implausible_value (NaN/inf/absurd on a valid axis), unsupported
/// (BIT messages: recognised, reported, not data). rejects.good() counts samples.
struct KvhStats {
  std::uint64_t samples = 0;
  std::uint64_t bit_messages = 0;
  std::uint64_t bytes_in = 0;
  std::uint64_t bytes_skipped = 0;
  std::uint64_t lost_samples = 0;   // sum of sequence gaps
  std::uint64_t sequence_gaps = 0;  // number of gaps
  RejectCounters rejects;

  /// Calls f(name, count) for each counter besides `rejects` (navdecode's stats keys).
  template <class F>
  void for_each(F&& f) const {
    f(std::string_view("samples"), samples);
    f(std::string_view("bit_messages"), bit_messages);
    f(std::string_view("lost_samples"), lost_samples);
    f(std::string_view("sequence_gaps"), sequence_gaps);
    f(std::string_view("bytes_in"), bytes_in);
    f(std::string_view("bytes_skipped"), bytes_skipped);
  }
};

}  // namespace drivers::kvh

// The names sim/ and daemon/ (configuration, bridges, encoders) use in namespace drivers.
namespace drivers {
using kvh::KvhAccelMode;
using kvh::KvhAngleUnit;
using kvh::KvhConfig;
using kvh::KvhFormat;
using kvh::KvhGyroMode;
using kvh::KvhRawFrame;
using kvh::KvhSample;
using kvh::kKvhLenA;
using kvh::kKvhMaxFrameLen;
using kvh::kKvhStatusAllGood;
using kvh::kStandardGravity_mps2;
}  // namespace drivers
