// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/decode.hpp"

namespace drivers::nmea {
namespace {

template <class T, RejectReason (*F)(const Sentence&, T&, FieldCounters&) noexcept>
RejectReason run(const Sentence& s, MonoTimeNs t, Message& out, FieldCounters& issues) noexcept {
  T& m = out.emplace<T>();
  m.t_rx_ns = t;
  return F(s, m, issues);
}

}  // namespace

RejectReason decode(const Sentence& s, MonoTimeNs t_rx_ns, Message& out, FieldCounters& issues) noexcept {
  const std::string_view f = s.formatter;
  if (f == "PASHR" && s.raw[0] == '$') return run<Pashr, decode_pashr>(s, t_rx_ns, out, issues);
  if (s.talker.size() != 2 || f.size() != 3 || s.raw.empty() || s.raw[0] != '$')
    return RejectReason::unknown_sentence;
  switch (f[0]) {
    case 'G':
      if (f == "GGA") return run<Gga, decode_gga>(s, t_rx_ns, out, issues);
      if (f == "GST") return run<Gst, decode_gst>(s, t_rx_ns, out, issues);
      break;
    case 'R':
      if (f == "RMC") return run<Rmc, decode_rmc>(s, t_rx_ns, out, issues);
      break;
    case 'Z':
      if (f == "ZDA") return run<Zda, decode_zda>(s, t_rx_ns, out, issues);
      break;
    case 'V':
      if (f == "VTG") return run<Vtg, decode_vtg>(s, t_rx_ns, out, issues);
      break;
    case 'H':
      if (f == "HDT") return run<Hdt, decode_hdt>(s, t_rx_ns, out, issues);
      break;
    case 'D':
      if (f == "DBT") return run<Dbt, decode_dbt>(s, t_rx_ns, out, issues);
      if (f == "DPT") return run<Dpt, decode_dpt>(s, t_rx_ns, out, issues);
      break;
    default:
      break;
  }
  return RejectReason::unknown_sentence;
}

}  // namespace drivers::nmea
