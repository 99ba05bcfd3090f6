#include "shipdynamics/SweepRecord.hpp"

#include <cstring>
#include <stdexcept>

namespace slosh {

// A field added to one of these structs must be written and read below, or
// a merged or MPI sweep silently loses it: these sizes fail the build until
// it is (then update them, after adding the field to write_point/read_point).
static_assert(sizeof(SweepPoint) == sizeof(WaveRunResult) + sizeof(double), "SweepPoint: serialise the new field");
static_assert(sizeof(RecordStatistics) == 4 * sizeof(double), "RecordStatistics: serialise the new field");
static_assert(sizeof(WelchSpectrum) == 2 * sizeof(std::vector<double>) + sizeof(double) + sizeof(long),
              "WelchSpectrum: serialise the new field");
static_assert(sizeof(SeaStateSeed) == sizeof(std::uint64_t) + 3 * sizeof(std::vector<double>) +
                                          2 * sizeof(RecordStatistics) + 2 * sizeof(WelchSpectrum) + sizeof(double) +
                                          sizeof(SolverStats) + sizeof(double) + sizeof(std::vector<std::string>),
              "SeaStateSeed: serialise the new field");
static_assert(sizeof(HydroCoefficients) == 4 * sizeof(double), "HydroCoefficients: serialise the new field");
static_assert(sizeof(SolverStats) == 5 * sizeof(long), "SolverStats: serialise the new field");
static_assert(sizeof(RollExtremum) == 2 * sizeof(double), "RollExtremum: serialise the new field");
static_assert(sizeof(FirstHarmonic) == 4 * sizeof(double), "FirstHarmonic: serialise the new field");
static_assert(sizeof(MeanStd) == 2 * sizeof(double), "MeanStd: serialise the new field");
static_assert(sizeof(ForcedRun) == sizeof(ForcedRollResult) + sizeof(double), "ForcedRun: serialise the new field");
#if defined(__x86_64__) && defined(__GLIBCXX__) && !defined(_GLIBCXX_DEBUG)
// The structs with strings and vectors, by their size on x86-64 with libstdc++.
static_assert(sizeof(WaveRunResult) == 440, "WaveRunResult changed: serialise the new field");
static_assert(sizeof(RollRunResult) == 216, "RollRunResult changed: serialise the new field");
static_assert(sizeof(SteadyAmplitude) == 48, "SteadyAmplitude changed: serialise the new field");
static_assert(sizeof(SteadyEstimate) == 96, "SteadyEstimate changed: serialise the new field");
static_assert(sizeof(Channel) == 88, "Channel changed: serialise the new field");
static_assert(sizeof(History) == 48, "History changed: serialise the new field");
static_assert(sizeof(ForcedRollResult) == 352, "ForcedRollResult changed: serialise the new field");
static_assert(sizeof(CycleStatistics) == 176, "CycleStatistics changed: serialise the new field");
#endif

void ByteWriter::u64(std::uint64_t v) {
  char b[8];
  std::memcpy(b, &v, 8);
  buf_.append(b, 8);
}

void ByteWriter::f64(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  u64(u);
}

void ByteWriter::text(const std::string& s) {
  u64(s.size());
  buf_ += s;
}

void ByteWriter::doubles(const std::vector<double>& v) {
  u64(v.size());
  if (!v.empty()) buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

void ByteReader::fail(const std::string& why) const {
  throw std::runtime_error(what_ + ": " + why + " (at byte " + std::to_string(pos_) + ")");
}

void ByteReader::need(std::size_t n) const {
  if (n > buf_.size() - pos_) fail("truncated record");
}

std::uint64_t ByteReader::u64() {
  need(8);
  std::uint64_t v;
  std::memcpy(&v, buf_.data() + pos_, 8);
  pos_ += 8;
  return v;
}

double ByteReader::f64() {
  const std::uint64_t u = u64();
  double v;
  std::memcpy(&v, &u, 8);
  return v;
}

std::string ByteReader::text() {
  const std::uint64_t n = u64();
  need(n);
  std::string s = buf_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::vector<double> ByteReader::doubles() {
  const std::uint64_t n = u64();
  if (n > (buf_.size() - pos_) / sizeof(double)) fail("truncated record");
  std::vector<double> v(n);
  if (n) std::memcpy(v.data(), buf_.data() + pos_, n * sizeof(double));
  pos_ += n * sizeof(double);
  return v;
}

namespace {
void write_stats(ByteWriter& w, const SolverStats& s) {
  w.i64(s.steps);
  w.i64(s.rhs_evals);
  w.i64(s.error_test_failures);
  w.i64(s.nonlinear_iterations);
  w.i64(s.nonlinear_failures);
}
SolverStats read_stats(ByteReader& r) {
  SolverStats s;
  s.steps = r.i64();
  s.rhs_evals = r.i64();
  s.error_test_failures = r.i64();
  s.nonlinear_iterations = r.i64();
  s.nonlinear_failures = r.i64();
  return s;
}
void write_channel(ByteWriter& w, const Channel& ch) {
  w.text(ch.name);
  w.text(ch.unit);
  w.u64(static_cast<std::uint64_t>(ch.kind));
  w.f64(ch.reference);
  w.f64(ch.threshold);
}
Channel read_channel(ByteReader& r) {
  Channel ch;
  ch.name = r.text();
  ch.unit = r.text();
  const std::uint64_t kind = r.u64();
  if (kind > static_cast<std::uint64_t>(ChannelKind::IntegralSinceSample)) r.fail("unknown channel kind");
  ch.kind = static_cast<ChannelKind>(kind);
  ch.reference = r.f64();
  ch.threshold = r.f64();
  return ch;
}
void write_history(ByteWriter& w, const History& h) {
  w.u64(h.channels.size());
  for (std::size_t c = 0; c < h.channels.size(); ++c) {
    write_channel(w, h.channels[c]);
    w.doubles(h.columns[c]);
  }
}
History read_history(ByteReader& r) {
  History h;
  const std::uint64_t nch = r.u64();
  if (nch > 1u << 20) r.fail("impossible channel count");
  for (std::uint64_t c = 0; c < nch; ++c) {
    h.channels.push_back(read_channel(r));
    h.columns.push_back(r.doubles());
  }
  return h;
}
void write_strings(ByteWriter& w, const std::vector<std::string>& v) {
  w.u64(v.size());
  for (const std::string& s : v) w.text(s);
}
std::vector<std::string> read_strings(ByteReader& r) {
  const std::uint64_t n = r.u64();
  if (n > 1u << 20) r.fail("impossible string count");
  std::vector<std::string> v;
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(r.text());
  return v;
}
void write_mean_std(ByteWriter& w, const MeanStd& m) {
  w.f64(m.mean);
  w.f64(m.std);
}
MeanStd read_mean_std(ByteReader& r) {
  MeanStd m;
  m.mean = r.f64();
  m.std = r.f64();
  return m;
}
}  // namespace

void write_point(ByteWriter& w, const SweepPoint& p) {
  const WaveRunResult& x = p.result;
  w.f64(p.wall_s);
  w.f64(x.omega);
  w.f64(x.coeff.A44);
  w.f64(x.coeff.B44);
  w.f64(x.coeff.alpha0);
  w.u64(x.coeff.extrapolated);
  // run
  const RollRunResult& run = x.run;
  write_history(w, run.history);
  w.u64(run.extrema.size());
  for (const RollExtremum& e : run.extrema) {
    w.f64(e.t);
    w.f64(e.phi);
  }
  write_stats(w, run.stats);
  w.f64(run.t_end);
  w.u64(run.stopped_early);
  w.text(run.failure);
  w.i64(run.coupling_steps);
  w.i64(run.coupling_passes);
  w.i64(run.unconverged_intervals);
  w.f64(run.tank_seconds);
  w.u64(run.warnings.size());
  for (const std::string& s : run.warnings) w.text(s);
  // steady
  w.f64(x.steady.amplitude);
  w.doubles(x.steady.per_period);
  w.f64(x.steady.spread);
  w.u64(x.steady.periodic);
  const SteadyEstimate& e = x.steady_state;
  w.u64(static_cast<std::uint64_t>(e.method));
  w.f64(e.amplitude);
  w.f64(e.uncertainty);
  w.f64(e.floquet_max);
  w.f64(e.residual);
  w.i64(e.newton_iterations);
  w.i64(e.orbit_periods);
  w.f64(e.orbit_wall_s);
  w.text(e.note);
  w.i64(x.periods_run);
  w.text(x.stop_reason);
}

SweepPoint read_point(ByteReader& r) {
  SweepPoint p;
  WaveRunResult& x = p.result;
  p.wall_s = r.f64();
  x.omega = r.f64();
  x.coeff.A44 = r.f64();
  x.coeff.B44 = r.f64();
  x.coeff.alpha0 = r.f64();
  x.coeff.extrapolated = r.u64() != 0;
  RollRunResult& run = x.run;
  run.history = read_history(r);
  const std::uint64_t nex = r.u64();
  if (nex > (1ull << 40)) r.fail("impossible extremum count");
  for (std::uint64_t i = 0; i < nex; ++i) {
    RollExtremum e;
    e.t = r.f64();
    e.phi = r.f64();
    run.extrema.push_back(e);
  }
  run.stats = read_stats(r);
  run.t_end = r.f64();
  run.stopped_early = r.u64() != 0;
  run.failure = r.text();
  run.coupling_steps = r.i64();
  run.coupling_passes = r.i64();
  run.unconverged_intervals = r.i64();
  run.tank_seconds = r.f64();
  const std::uint64_t nw = r.u64();
  if (nw > 1u << 20) r.fail("impossible warning count");
  for (std::uint64_t i = 0; i < nw; ++i) run.warnings.push_back(r.text());
  x.steady.amplitude = r.f64();
  x.steady.per_period = r.doubles();
  x.steady.spread = r.f64();
  x.steady.periodic = r.u64() != 0;
  SteadyEstimate& e = x.steady_state;
  const std::uint64_t m = r.u64();
  if (m > static_cast<std::uint64_t>(SteadyMethod::Extrapolated)) r.fail("unknown steady-state method");
  e.method = static_cast<SteadyMethod>(m);
  e.amplitude = r.f64();
  e.uncertainty = r.f64();
  e.floquet_max = r.f64();
  e.residual = r.f64();
  e.newton_iterations = static_cast<int>(r.i64());
  e.orbit_periods = r.i64();
  e.orbit_wall_s = r.f64();
  e.note = r.text();
  x.periods_run = static_cast<int>(r.i64());
  x.stop_reason = r.text();
  return p;
}

void write_forced(ByteWriter& w, const ForcedRun& f) {
  const ForcedRollResult& x = f.result;
  w.f64(f.wall_s);
  w.f64(x.omega);
  w.f64(x.harmonic.amplitude);
  w.f64(x.harmonic.phase_lag);
  w.f64(x.harmonic.in_phase);
  w.f64(x.harmonic.quadrature);
  for (double v : {x.last_periods.amplitude, x.last_periods.phase_lag, x.last_periods.in_phase, x.last_periods.quadrature})
    w.f64(v);
  w.u64(static_cast<std::uint64_t>(x.steady_method));
  w.f64(x.amplitude_uncertainty);
  w.f64(x.phase_uncertainty);
  w.f64(x.floquet_max);
  w.i64(x.orbit_periods);
  w.text(x.steady_note);
  w.doubles(x.per_period_amplitude);
  w.u64(x.periodic);
  write_history(w, x.history);
  w.u64(x.cycle_stats.size());
  for (const CycleStatistics& c : x.cycle_stats) {
    write_channel(w, c.channel);
    w.doubles(c.per_cycle);
    w.doubles(c.dimensionless);
    w.i64(c.wetted_cycles);
    write_mean_std(w, c.dimensional_stats);
    write_mean_std(w, c.dimensionless_stats);
  }
  w.i64(x.first_statistics_period);
  write_stats(w, x.stats);
  write_strings(w, x.warnings);
  w.text(x.failure);
}

ForcedRun read_forced(ByteReader& r) {
  ForcedRun f;
  ForcedRollResult& x = f.result;
  f.wall_s = r.f64();
  x.omega = r.f64();
  x.harmonic.amplitude = r.f64();
  x.harmonic.phase_lag = r.f64();
  x.harmonic.in_phase = r.f64();
  x.harmonic.quadrature = r.f64();
  x.last_periods.amplitude = r.f64();
  x.last_periods.phase_lag = r.f64();
  x.last_periods.in_phase = r.f64();
  x.last_periods.quadrature = r.f64();
  const std::uint64_t m = r.u64();
  if (m > static_cast<std::uint64_t>(SteadyMethod::Extrapolated)) r.fail("unknown steady-state method");
  x.steady_method = static_cast<SteadyMethod>(m);
  x.amplitude_uncertainty = r.f64();
  x.phase_uncertainty = r.f64();
  x.floquet_max = r.f64();
  x.orbit_periods = r.i64();
  x.steady_note = r.text();
  x.per_period_amplitude = r.doubles();
  x.periodic = r.u64() != 0;
  x.history = read_history(r);
  const std::uint64_t n = r.u64();
  if (n > 1u << 20) r.fail("impossible statistics count");
  for (std::uint64_t i = 0; i < n; ++i) {
    CycleStatistics c;
    c.channel = read_channel(r);
    c.per_cycle = r.doubles();
    c.dimensionless = r.doubles();
    c.wetted_cycles = static_cast<int>(r.i64());
    c.dimensional_stats = read_mean_std(r);
    c.dimensionless_stats = read_mean_std(r);
    x.cycle_stats.push_back(std::move(c));
  }
  x.first_statistics_period = static_cast<int>(r.i64());
  x.stats = read_stats(r);
  x.warnings = read_strings(r);
  x.failure = r.text();
  return f;
}

std::string forced_bytes(const ForcedRun& f) {
  ByteWriter w;
  write_forced(w, f);
  return w.bytes();
}

ForcedRun forced_from_bytes(const std::string& bytes, const std::string& what) {
  ByteReader r(bytes, what);
  ForcedRun f = read_forced(r);
  if (!r.done()) r.fail("trailing bytes after the record");
  return f;
}

std::string point_bytes(const SweepPoint& p) {
  ByteWriter w;
  write_point(w, p);
  return w.bytes();
}

SweepPoint point_from_bytes(const std::string& bytes, const std::string& what) {
  ByteReader r(bytes, what);
  SweepPoint p = read_point(r);
  if (!r.done()) r.fail("trailing bytes after the record");
  return p;
}

namespace {
void write_record_stats(ByteWriter& w, const RecordStatistics& s) {
  w.f64(s.mean);
  w.f64(s.std);
  w.f64(s.significant);
  w.f64(s.max_abs);
}
RecordStatistics read_record_stats(ByteReader& r) {
  RecordStatistics s;
  s.mean = r.f64();
  s.std = r.f64();
  s.significant = r.f64();
  s.max_abs = r.f64();
  return s;
}
void write_welch(ByteWriter& w, const WelchSpectrum& s) {
  w.doubles(s.omega);
  w.doubles(s.density);
  w.f64(s.d_omega);
  w.i64(s.segments);
}
WelchSpectrum read_welch(ByteReader& r) {
  WelchSpectrum s;
  s.omega = r.doubles();
  s.density = r.doubles();
  s.d_omega = r.f64();
  s.segments = static_cast<int>(r.i64());
  return s;
}
}  // namespace

std::string seed_bytes(const SeaStateSeed& s) {
  ByteWriter w;
  w.u64(s.seed);
  w.doubles(s.time);
  w.doubles(s.roll);
  w.doubles(s.elevation);
  write_record_stats(w, s.roll_stats);
  write_record_stats(w, s.wave_stats);
  write_welch(w, s.roll_spectrum);
  write_welch(w, s.wave_spectrum);
  w.f64(s.linear_roll_variance);
  write_stats(w, s.solver);
  w.f64(s.wall_s);
  w.u64(s.warnings.size());
  for (const std::string& x : s.warnings) w.text(x);
  return w.bytes();
}

SeaStateSeed seed_from_bytes(const std::string& bytes, const std::string& what) {
  ByteReader r(bytes, what);
  SeaStateSeed s;
  s.seed = r.u64();
  s.time = r.doubles();
  s.roll = r.doubles();
  s.elevation = r.doubles();
  s.roll_stats = read_record_stats(r);
  s.wave_stats = read_record_stats(r);
  s.roll_spectrum = read_welch(r);
  s.wave_spectrum = read_welch(r);
  s.linear_roll_variance = r.f64();
  s.solver = read_stats(r);
  s.wall_s = r.f64();
  const std::uint64_t n = r.u64();
  if (n > 1u << 20) r.fail("impossible warning count");
  for (std::uint64_t i = 0; i < n; ++i) s.warnings.push_back(r.text());
  if (!r.done()) r.fail("trailing bytes after the record");
  return s;
}

}  // namespace slosh
