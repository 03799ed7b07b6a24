// drivers/common: the shared framer vocabulary of navd's drivers (README).
//
// Every protocol folder under drivers/ (nmea, dvl, depth, kvh, ...) builds on
// these few pieces, so framers look alike and the transports only move bytes:
//
//   rx_chunk.hpp          RxChunk: a received byte span + its CLOCK_MONOTONIC
//                         receive stamp `t_rx_ns` (int64 ns). Stamped once, at
//                         the I/O edge, by the transport; every message parsed
//                         from the chunk carries that stamp.
//   frame_result.hpp      FrameStatus {good, bad, need_more}, RejectReason,
//                         FrameResult {status, reason, consumed}: what one step
//                         of a framer over a byte span returns.
//   reject_counters.hpp   RejectCounters: one uint64 counter per RejectReason,
//                         with stable snake_case names (navdecode's "stats").
//   line_accumulator.hpp  LineAccumulator<Capacity>: fixed-capacity text-line
//                         framer (LF-terminated, CR stripped, optional start
//                         characters with restart-on-start resync, overflow ->
//                         bad_length then skip to the next line end). Works on
//                         arbitrary chunk boundaries, never allocates, never
//                         reads past the span it is given.
//   line_parser.hpp       feed_chunk(): every parser's feed() loop (step over a
//                         chunk, callback per good message); LineParser<Cap,
//                         Message, Decode>: a whole one-line-per-message parser
//                         (LineAccumulator + decode + counting), used by the
//                         Water Linked JSON/serial and PD6 parsers.
//   frame_buffer.hpp      FrameBuffer<Capacity>: fixed-capacity byte buffer for
//                         binary framers (append what fits, look at the bytes,
//                         discard a prefix). No allocation.
//   hex.hpp               hex_value(): one hex digit (either case) -> 0..15 / -1.
//   crc.hpp               constexpr table-driven CRC (Rocksoft/Williams model:
//                         width, poly, init, refin, refout, xorout) with ready
//                         presets crc8_07 (Water Linked wrz), crc16_modbus
//                         (Keller), crc32_mpeg2 (KVH), each test-checked against
//                         the catalogue check value of "123456789".
//
// The framer contract (architecture.md, "Parser and reader are separate"):
//   FrameResult r = framer.step(bytes);  // consumes r.consumed bytes (> 0
//                                        // whenever bytes is non-empty)
//   good      -> a complete, validated frame/message is available
//   bad       -> r.reason says why something was thrown away (count it)
//   need_more -> all bytes were absorbed, feed the next chunk
// A caller loops until the span is empty. Nothing throws at run time.
//
// This header only documents; include the pieces you use.
#pragma once
