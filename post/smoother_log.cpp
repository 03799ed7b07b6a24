// SPDX-License-Identifier: Apache-2.0
#include "post/smoother_log.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "drivers/common/errno_text.hpp"

namespace post {

namespace {
constexpr int kN = nav::sx::kN;
constexpr int kC = nav::kCoupledStates;
constexpr int kU = kN - kC;
constexpr int kDense = nav::sx::kGyroBias;  ///< rows of Phi_c that are dense (covariance.hpp)
constexpr int kBias = kC - kDense;
constexpr char kMagic[8] = {'N', 'A', 'V', 'S', 'M', 'T', 'H', '1'};
constexpr std::size_t kHeaderBytes = 8 + 3 * 4;
constexpr std::size_t kRecordOverhead = 8 + 4;
constexpr std::size_t kReadBlock = 4u << 20;

double bits_to_double(std::int64_t v) {
  double d;
  std::memcpy(&d, &v, sizeof d);
  return d;
}
std::int64_t double_to_bits(double d) {
  std::int64_t v;
  std::memcpy(&v, &d, sizeof v);
  return v;
}
}  // namespace

std::size_t propagation_doubles() { return kDense * kC + kBias + kU; }
std::size_t update_doubles(int dof) {
  const std::size_t m = static_cast<std::size_t>(dof);
  return 2 * m * kN + m * m + m + 9;
}
std::size_t map_doubles() { return kN * kN; }
std::size_t node_doubles() { return 2 + 3 + 3 + 4 + 3 + 1 + kN * (kN + 1) / 2; }

SmootherLogWriter::SmootherLogWriter(const std::string& path, double node_interval_s)
    : path_(path), interval_ns_(std::max<std::int64_t>(1, static_cast<std::int64_t>(node_interval_s * 1e9))) {
  scratch_.resize(std::max({propagation_doubles(), update_doubles(3), map_doubles(), node_doubles()}));
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    error_ = path + ": " + drivers::errno_text(errno);
    return;
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1u << 20);
  const std::uint32_t dims[3] = {kN, kC, kDense};
  if (std::fwrite(kMagic, 1, 8, file_) != 8 || std::fwrite(dims, 4, 3, file_) != 3) error_ = path + ": write failed";
  bytes_ = kHeaderBytes;
}

SmootherLogWriter::~SmootherLogWriter() {
  if (file_) std::fclose(file_);
}

void SmootherLogWriter::remember(const nav::Nominal& x, const StateMat& P) {
  last_x_ = x;
  last_P_ = P;
  have_last_ = true;
}

void SmootherLogWriter::write_record(RecordKind kind, int dof, std::size_t n) {
  if (!file_ || !error_.empty()) return;
  unsigned char head[8] = {static_cast<unsigned char>(kind), static_cast<unsigned char>(dof), 0, 0, 0, 0, 0, 0};
  const std::uint32_t n32 = static_cast<std::uint32_t>(n);
  std::memcpy(head + 4, &n32, 4);
  const std::uint32_t total = static_cast<std::uint32_t>(kRecordOverhead + 8 * n);
  if (std::fwrite(head, 1, 8, file_) != 8 || std::fwrite(scratch_.data(), 8, n, file_) != n ||
      std::fwrite(&total, 4, 1, file_) != 1)
    error_ = path_ + ": " + drivers::errno_text(errno);
  bytes_ += total;
}

void SmootherLogWriter::flush_propagation() {
  if (!pending_) return;
  double* d = scratch_.data();
  for (int r = 0; r < kDense; ++r)
    for (int c = 0; c < kC; ++c) *d++ = phi_c_(r, c);
  for (int i = kDense; i < kC; ++i) *d++ = phi_c_(i, i);
  for (int i = 0; i < kU; ++i) *d++ = phi_u_(i);
  write_record(RecordKind::propagation, 0, propagation_doubles());
  pending_ = false;
}

void SmootherLogWriter::write_node(const nav::Nominal& x, const StateMat& P) {
  double* d = scratch_.data();
  *d++ = bits_to_double(x.nav.t.ns);
  *d++ = bits_to_double(utc_offset_ns_ ? x.nav.t.ns + *utc_offset_ns_ : kUnknownUtc);
  *d++ = x.nav.position.lat_rad;
  *d++ = x.nav.position.lon_rad;
  *d++ = x.nav.position.h_m;
  for (int i = 0; i < 3; ++i) *d++ = x.nav.v_n_mps(i);
  *d++ = x.nav.q_n_b.w();
  *d++ = x.nav.q_n_b.x();
  *d++ = x.nav.q_n_b.y();
  *d++ = x.nav.q_n_b.z();
  for (int i = 0; i < 3; ++i) *d++ = x.dvl_misalignment_rad(i);
  *d++ = x.dvl_scale_factor;
  for (int r = 0; r < kN; ++r)
    for (int c = r; c < kN; ++c) *d++ = P(r, c);
  write_record(RecordKind::node, 0, node_doubles());
  ++nodes_;
}

void SmootherLogWriter::on_propagated(const nav::Nominal& x, const StateMat& P, double, const nav::CoupledMat& phi_coupled,
                                      const nav::UncoupledVec& phi_uncoupled) {
  if (pending_) {
    phi_c_ = (phi_coupled * phi_c_).eval();
    phi_u_ = phi_uncoupled.cwiseProduct(phi_u_);
  } else {
    phi_c_ = phi_coupled;
    phi_u_ = phi_uncoupled;
    pending_ = true;
  }
  remember(x, P);
  if (x.nav.t.ns >= next_node_ns_) {
    flush_propagation();
    write_node(x, P);
    next_node_ns_ = (x.nav.t.ns / interval_ns_ + 1) * interval_ns_;
  }
}

void SmootherLogWriter::on_updated(const nav::Nominal& x, const StateMat& P, const Eigen::Map<const Eigen::MatrixXd>& H,
                                   const Eigen::Map<const Eigen::MatrixXd>& K,
                                   const Eigen::Map<const Eigen::MatrixXd>& S_inv,
                                   const Eigen::Map<const Eigen::VectorXd>& S_inv_y, const nav::Mat3& G_att) {
  flush_propagation();
  const int m = static_cast<int>(H.rows());
  double* d = scratch_.data();
  for (int c = 0; c < kN; ++c)
    for (int r = 0; r < m; ++r) *d++ = H(r, c);
  for (int c = 0; c < m; ++c)
    for (int r = 0; r < kN; ++r) *d++ = K(r, c);
  for (int c = 0; c < m; ++c)
    for (int r = 0; r < m; ++r) *d++ = S_inv(r, c);
  for (int r = 0; r < m; ++r) *d++ = S_inv_y(r);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) *d++ = G_att(r, c);
  write_record(RecordKind::update, m, update_doubles(m));
  remember(x, P);
}

void SmootherLogWriter::on_linear_map(const nav::Nominal& x, const StateMat& P, const StateMat& J) {
  flush_propagation();
  std::memcpy(scratch_.data(), J.data(), sizeof(double) * kN * kN);
  write_record(RecordKind::map, 0, map_doubles());
  remember(x, P);
}

void SmootherLogWriter::on_checkpoint(std::size_t slot) {
  if (slot >= marks_.size()) marks_.resize(slot + 1);
  Mark& m = marks_[slot];
  m.valid = true;
  m.bytes = bytes_;
  m.nodes = nodes_;
  m.next_node_ns = next_node_ns_;
  m.pending = pending_;
  m.have_last = have_last_;
  if (pending_) {
    m.phi_c = phi_c_;
    m.phi_u = phi_u_;
  }
  if (have_last_) {
    m.last_x = last_x_;
    m.last_P = last_P_;
  }
}

void SmootherLogWriter::on_rollback(std::size_t slot) {
  if (!file_ || !error_.empty()) return;
  if (slot >= marks_.size() || !marks_[slot].valid) {
    error_ = path_ + ": the filter rolled back to a checkpoint taken before the log was attached";
    return;
  }
  const Mark& m = marks_[slot];
  // Flush the buffered records first, then cut the file to the checkpoint's length (the reader
  // reads from the end, so nothing after it may stay) and write on from there.
  if (std::fflush(file_) != 0 || ::ftruncate(::fileno(file_), static_cast<off_t>(m.bytes)) != 0 ||
      std::fseek(file_, static_cast<long>(m.bytes), SEEK_SET) != 0) {
    error_ = path_ + ": " + drivers::errno_text(errno);
    return;
  }
  bytes_ = m.bytes;
  nodes_ = m.nodes;
  next_node_ns_ = m.next_node_ns;
  pending_ = m.pending;
  have_last_ = m.have_last;
  if (pending_) {
    phi_c_ = m.phi_c;
    phi_u_ = m.phi_u;
  }
  if (have_last_) {
    last_x_ = m.last_x;
    last_P_ = m.last_P;
  }
}

bool SmootherLogWriter::finish() {
  if (!file_) return false;
  flush_propagation();
  if (have_last_) write_node(last_x_, last_P_);
  if (std::fclose(file_) != 0 && error_.empty()) error_ = path_ + ": " + drivers::errno_text(errno);
  file_ = nullptr;
  return error_.empty();
}

void decode_node(const double* d, ForwardNode& n, StateMat& P) {
  n.t_ns = double_to_bits(d[0]);
  n.utc_unix_ns = double_to_bits(d[1]);
  n.position = nav::Geodetic{d[2], d[3], d[4]};
  n.v_n_mps = nav::Vec3(d[5], d[6], d[7]);
  n.q_n_b = nav::Quat(d[8], d[9], d[10], d[11]);
  n.misalignment_rad = nav::Vec3(d[12], d[13], d[14]);
  n.scale_factor = d[15];
  d += 16;
  for (int r = 0; r < kN; ++r)
    for (int c = r; c < kN; ++c) P(r, c) = P(c, r) = *d++;
}

void decode_propagation(const double* d, StateMat& phi) {
  phi.setZero();
  for (int r = 0; r < kDense; ++r)
    for (int c = 0; c < kC; ++c) phi(r, c) = *d++;
  for (int i = kDense; i < kC; ++i) phi(i, i) = *d++;
  for (int i = kC; i < kN; ++i) phi(i, i) = *d++;
}

SmootherLogReader::SmootherLogReader(const std::string& path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    error_ = path + ": " + drivers::errno_text(errno);
    return;
  }
  char magic[8];
  std::uint32_t dims[3];
  if (std::fread(magic, 1, 8, file_) != 8 || std::memcmp(magic, kMagic, 8) != 0 || std::fread(dims, 4, 3, file_) != 3) {
    error_ = path + ": not a smoother log";
    return;
  }
  if (dims[0] != static_cast<std::uint32_t>(kN) || dims[1] != static_cast<std::uint32_t>(kC) ||
      dims[2] != static_cast<std::uint32_t>(kDense)) {
    error_ = path + ": written with another state layout";
    return;
  }
  std::fseek(file_, 0, SEEK_END);
  size_ = static_cast<std::uint64_t>(std::ftell(file_));
  header_ = kHeaderBytes;
  pos_ = size_;
  buf_start_ = size_;
}

SmootherLogReader::~SmootherLogReader() {
  if (file_) std::fclose(file_);
}

bool SmootherLogReader::load(std::uint64_t end) {
  const std::uint64_t start = end > header_ + kReadBlock ? end - kReadBlock : header_;
  buf_.resize(end - start);
  std::fseek(file_, static_cast<long>(start), SEEK_SET);
  if (std::fread(buf_.data(), 1, buf_.size(), file_) != buf_.size()) {
    error_ = "smoother log: read failed";
    return false;
  }
  buf_start_ = start;
  return true;
}

bool SmootherLogReader::previous(LogRecordView& out) {
  if (!ok() || pos_ <= header_) return false;
  if (pos_ < header_ + kRecordOverhead) {
    error_ = "smoother log: damaged at its start";
    return false;
  }
  if (pos_ - 4 < buf_start_ && !load(pos_)) return false;
  std::uint32_t total;
  std::memcpy(&total, buf_.data() + (pos_ - 4 - buf_start_), 4);
  if (total < kRecordOverhead || total > pos_ - header_ || total > kReadBlock) {
    error_ = "smoother log: damaged record before byte " + std::to_string(pos_);
    return false;
  }
  const std::uint64_t begin = pos_ - total;
  if (begin < buf_start_ && !load(pos_)) return false;
  const unsigned char* p = buf_.data() + (begin - buf_start_);
  std::uint32_t n;
  std::memcpy(&n, p + 4, 4);
  if (kRecordOverhead + 8ull * n != total || p[0] < 1 || p[0] > 4) {
    error_ = "smoother log: damaged record at byte " + std::to_string(begin);
    return false;
  }
  out.kind = static_cast<RecordKind>(p[0]);
  out.dof = p[1];
  out.data.resize(n);
  std::memcpy(out.data.data(), p + 8, 8ull * n);
  pos_ = begin;
  return true;
}

}  // namespace post
