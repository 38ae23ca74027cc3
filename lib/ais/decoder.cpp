#include "ais/decoder.hpp"

#include <stdexcept>

#include "ais/decode.hpp"
#include "ais/nmea.hpp"

namespace forehand::ais {

void DecodeStats::add_bad(size_t line, std::string reason) {
  ++bad;
  if (bad_lines.size() < kKeptBad) bad_lines.push_back({line, std::move(reason)});
}

NmeaDecoder::NmeaDecoder(DecoderOptions options) : options_(options) {}

std::optional<Decoded> NmeaDecoder::complete(const Payload& p, std::optional<double> time_s, std::string_view source,
                                             bool own_ship, size_t line_no) {
  try {
    Decoded d{decode(p), time_s, std::string(source), own_ship, line_no};
    ++stats_.messages;
    ++stats_.by_type[static_cast<size_t>(d.msg.type)];
    return d;
  } catch (const std::invalid_argument& e) {
    stats_.add_bad(line_no, e.what());
    return std::nullopt;
  }
}

void NmeaDecoder::expire(size_t line_no, std::optional<double> time_s) {
  for (auto& q : pending_) {
    if (!q.used) continue;
    const bool by_lines = line_no > q.first_line + options_.fragment_timeout_lines;
    const bool by_time = time_s && q.time_s && *time_s - *q.time_s > options_.fragment_timeout_s;
    if (by_lines || by_time) {
      q.used = false;
      ++stats_.incomplete;
      stats_.add_bad(q.first_line, "fragment 1 of " + std::to_string(q.fragments) + " never completed (timed out)");
    }
  }
}

std::optional<Decoded> NmeaDecoder::feed(std::string_view line, size_t line_no) {
  ++stats_.lines;
  Sentence s;
  if (const SentenceError e = parse_sentence(line, s); e != SentenceError::kNone) {
    // Blank lines and comments are not sentences, and not errors either.
    const bool blank = line.find_first_not_of(" \t\r\n") == std::string_view::npos;
    if (!blank && line[0] != '#') stats_.add_bad(line_no, to_string(e));
    return std::nullopt;
  }
  ++stats_.sentences;
  if (s.fragments == 1) {
    single_.clear();
    if (!single_.append(s.payload)) {
      stats_.add_bad(line_no, "bad payload character");
      return std::nullopt;
    }
    single_.set_fill(s.fill_bits);
    return complete(single_, s.tags.time_s, s.tags.source, s.own_ship, line_no);
  }
  expire(line_no, s.tags.time_s);
  // Later fragments often carry a tag block without s: (only a g: group), so a source joins
  // fragments only when both have one.
  std::string key;
  key.reserve(s.seq_id.size() + 2);
  key.push_back(s.channel);
  key.push_back('|');
  key.append(s.seq_id);
  Pending* slot = nullptr;
  for (auto& q : pending_) {
    if (q.used && q.key == key && (s.tags.source.empty() || q.source.empty() || q.source == s.tags.source)) slot = &q;
  }
  if (s.fragment == 1) {
    if (slot) {  // a new message under an id still pending: the old one lost a fragment
      ++stats_.incomplete;
      stats_.add_bad(slot->first_line, "fragment 1 of " + std::to_string(slot->fragments) + " never completed (id reused)");
    } else {
      for (auto& q : pending_)
        if (!q.used && !slot) slot = &q;
      if (!slot) {  // every slot busy: the oldest one gives way
        slot = &pending_[0];
        for (auto& q : pending_)
          if (q.first_line < slot->first_line) slot = &q;
        ++stats_.incomplete;
        stats_.add_bad(slot->first_line, "fragment 1 of " + std::to_string(slot->fragments) + " never completed (too many pending)");
      }
    }
    slot->used = true;
    slot->key = std::move(key);
    slot->fragments = s.fragments;
    slot->next = 2;
    slot->first_line = line_no;
    slot->time_s = s.tags.time_s;
    slot->source = std::string(s.tags.source);
    slot->own_ship = s.own_ship;
    slot->payload.clear();
    if (!slot->payload.append(s.payload)) {
      slot->used = false;
      stats_.add_bad(line_no, "bad payload character");
    }
    return std::nullopt;
  }
  if (!slot || slot->fragments != s.fragments || slot->next != s.fragment) {
    stats_.add_bad(line_no, "fragment " + std::to_string(s.fragment) + " of " + std::to_string(s.fragments) +
                                " without its earlier fragments");
    if (slot) {
      slot->used = false;
      ++stats_.incomplete;
    }
    return std::nullopt;
  }
  if (!slot->payload.append(s.payload)) {
    slot->used = false;
    stats_.add_bad(line_no, "bad payload character or payload too long");
    return std::nullopt;
  }
  if (s.fragment < s.fragments) {
    ++slot->next;
    return std::nullopt;
  }
  slot->used = false;
  slot->payload.set_fill(s.fill_bits);
  return complete(slot->payload, slot->time_s, slot->source, slot->own_ship, line_no);
}

void NmeaDecoder::finish() {
  for (auto& q : pending_) {
    if (!q.used) continue;
    q.used = false;
    ++stats_.incomplete;
    stats_.add_bad(q.first_line, "fragment 1 of " + std::to_string(q.fragments) + " never completed (input ended)");
  }
}

}  // namespace forehand::ais
