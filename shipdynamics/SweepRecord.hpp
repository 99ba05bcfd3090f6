#pragma once
// One frequency's result of a sweep (SweepPoint) as bytes, exactly: every
// double by its bits, every count, text and history channel. What a shard
// file (`slosh sweep --shard`) stores and what an MPI worker sends to rank 0,
// so that the files written from the records are the files a serial run
// writes (issue 15).

#include "shipdynamics/ForcedRoll.hpp"
#include "shipdynamics/SeaState.hpp"
#include "shipdynamics/Sweep.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slosh {

/// Appends values to a byte string (host byte order; the reader checks it).
class ByteWriter {
 public:
  void u64(std::uint64_t v);
  void i64(long long v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v);
  void text(const std::string& s);
  void doubles(const std::vector<double>& v);
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

/// Reads what a ByteWriter wrote; throws std::runtime_error naming `what`
/// when the bytes end early or hold an impossible length.
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string what) : buf_(bytes), what_(std::move(what)) {}
  std::uint64_t u64();
  long long i64() { return static_cast<long long>(u64()); }
  double f64();
  std::string text();
  std::vector<double> doubles();
  bool done() const { return pos_ == buf_.size(); }
  [[noreturn]] void fail(const std::string& why) const;

 private:
  const std::string& buf_;
  std::string what_;
  std::size_t pos_ = 0;
  void need(std::size_t n) const;
};

void write_point(ByteWriter& w, const SweepPoint& p);
SweepPoint read_point(ByteReader& r);

/// The point as one byte string, and back (what the task farm sends).
std::string point_bytes(const SweepPoint& p);
SweepPoint point_from_bytes(const std::string& bytes, const std::string& what);

/// One frequency of the forced rig (slosh forced) and its wall time.
struct ForcedRun {
  ForcedRollResult result;
  double wall_s = 0.0;
};
void write_forced(ByteWriter& w, const ForcedRun& f);
ForcedRun read_forced(ByteReader& r);
std::string forced_bytes(const ForcedRun& f);
ForcedRun forced_from_bytes(const std::string& bytes, const std::string& what);

/// One realisation of a sea state (slosh seastate, a sea-state compare).
std::string seed_bytes(const SeaStateSeed& s);
SeaStateSeed seed_from_bytes(const std::string& bytes, const std::string& what);

}  // namespace slosh
