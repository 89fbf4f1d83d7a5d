#include "fovea/Log.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <boost/crc.hpp>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace fovea {

namespace {

constexpr char kFileMagic[8] = {'F', 'O', 'V', 'E', 'A', 'L', 'O', 'G'};
constexpr char kFrameMagic[4] = {'F', 'R', 'M', '1'};
constexpr std::uint64_t kMaxBlock = std::uint64_t{1} << 31;  // 2 GiB: a larger size is corruption

template <class T>
void put(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xff));
}
void putString(std::string& out, const std::string& s) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

template <class T>
bool get(const std::string& in, std::size_t& at, T& value) {
  if (in.size() - at < sizeof(T) || at > in.size()) return false;
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + i])) << (8 * i);
  value = static_cast<T>(v);
  at += sizeof(T);
  return true;
}
bool getString(const std::string& in, std::size_t& at, std::string& s, std::uint64_t length) {
  if (in.size() - at < length) return false;
  s.assign(in, at, length);
  at += length;
  return true;
}

std::uint32_t crc32(const std::string& bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace

LogWriter::LogWriter(const std::filesystem::path& file) : file_(file), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot write log file");
  std::string header(kFileMagic, sizeof kFileMagic);
  put<std::uint32_t>(header, kFormatVersion);
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
}

LogEntry logEntryOf(const ParameterChange& change) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "module" << YAML::Value << change.module << YAML::Key << "parameter"
      << YAML::Value << change.parameter << YAML::Key << "value" << YAML::Value << change.value << YAML::EndMap;
  return {kParameterChange, "ParameterChange", 1, out.c_str()};
}

std::optional<ParameterChange> parameterChangeOf(const LogEntry& entry) {
  if (entry.name != kParameterChange) return std::nullopt;
  try {
    const YAML::Node n = YAML::Load(entry.payload);
    return ParameterChange{n["module"].as<std::string>(), n["parameter"].as<std::string>(),
                           n["value"].as<std::string>()};
  } catch (const YAML::Exception&) {
    throw std::runtime_error("log entry '" + entry.name + "' is not a parameter change");
  }
}

void LogWriter::write(std::uint64_t cycle, const Blackboard& blackboard, const std::vector<std::string>& names,
                      const std::vector<LogEntry>& notes) {
  std::string block;
  for (const auto& name : names) {
    const Blackboard::Entry* e = blackboard.find(name);
    if (!e) throw std::runtime_error("cannot log '" + name + "': no such representation");
    std::ostringstream payload;
    e->type->saveBinary(e->data.get(), payload);
    putString(block, name);
    putString(block, std::string(e->type->name));
    put<std::uint32_t>(block, static_cast<std::uint32_t>(e->type->version));
    const std::string bytes = payload.str();
    put<std::uint64_t>(block, bytes.size());
    block += bytes;
  }
  for (const LogEntry& note : notes) {
    putString(block, note.name);
    putString(block, note.type);
    put<std::uint32_t>(block, note.version);
    put<std::uint64_t>(block, note.payload.size());
    block += note.payload;
  }
  std::string frame(kFrameMagic, sizeof kFrameMagic);
  put<std::uint64_t>(frame, cycle);
  put<std::uint64_t>(frame, block.size());
  frame += block;
  put<std::uint32_t>(frame, crc32(block));
  out_.write(frame.data(), static_cast<std::streamsize>(frame.size()));
  out_.flush();
  if (!out_) throw std::runtime_error(file_.string() + ": writing the log failed");
}

LogReader::LogReader(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
  if (!in_) throw std::runtime_error(file.string() + ": cannot read log file");
  char magic[sizeof kFileMagic];
  std::array<unsigned char, 4> version{};
  if (!in_.read(magic, sizeof magic) || std::memcmp(magic, kFileMagic, sizeof magic) != 0) {
    throw std::runtime_error(file.string() + ": not a fovea log (no FOVEALOG header)");
  }
  if (!in_.read(reinterpret_cast<char*>(version.data()), version.size())) {
    throw std::runtime_error(file.string() + ": truncated log header");
  }
  const std::uint32_t v = version[0] | (version[1] << 8) | (version[2] << 16) | (static_cast<std::uint32_t>(version[3]) << 24);
  if (v != LogWriter::kFormatVersion) {
    throw std::runtime_error(file.string() + ": log format version " + std::to_string(v) + ", this fovea reads version " +
                             std::to_string(LogWriter::kFormatVersion));
  }
}

bool LogReader::fail(std::uint64_t offset, const std::string& what) {
  problem_ = file_.string() + ": " + what + " at byte " + std::to_string(offset) + " (after " + std::to_string(frames_) +
             " intact frames)";
  return false;
}

bool LogReader::next(LogFrame& frame) {
  if (!problem_.empty()) return false;
  const auto start = static_cast<std::uint64_t>(in_.tellg());
  char head[4 + 8 + 8];
  in_.read(head, sizeof head);
  if (in_.gcount() == 0) return false;  // clean end
  if (in_.gcount() != static_cast<std::streamsize>(sizeof head)) return fail(start, "truncated frame header");
  if (std::memcmp(head, kFrameMagic, 4) != 0) return fail(start, "corrupt frame (bad frame marker)");
  const std::string h(head, sizeof head);
  std::size_t at = 4;
  std::uint64_t cycle = 0;
  std::uint64_t size = 0;
  get(h, at, cycle);
  get(h, at, size);
  if (size > kMaxBlock) return fail(start, "corrupt frame (implausible size " + std::to_string(size) + ")");
  std::string block(size, '\0');
  in_.read(block.data(), static_cast<std::streamsize>(size));
  std::array<char, 4> crcBytes{};
  if (in_.gcount() != static_cast<std::streamsize>(size) || !in_.read(crcBytes.data(), crcBytes.size())) {
    return fail(start, "truncated frame");
  }
  std::uint32_t crc = 0;
  std::size_t crcAt = 0;
  get(std::string(crcBytes.data(), crcBytes.size()), crcAt, crc);
  if (crc != crc32(block)) return fail(start, "corrupt frame (checksum mismatch)");

  LogFrame parsed;
  parsed.cycle = cycle;
  at = 0;
  while (at < block.size()) {
    LogEntry e;
    std::uint32_t nameLength = 0;
    std::uint32_t typeLength = 0;
    std::uint64_t payloadLength = 0;
    if (!get(block, at, nameLength) || !getString(block, at, e.name, nameLength) || !get(block, at, typeLength) ||
        !getString(block, at, e.type, typeLength) || !get(block, at, e.version) || !get(block, at, payloadLength) ||
        !getString(block, at, e.payload, payloadLength)) {
      return fail(start, "corrupt frame (entry overruns the frame)");
    }
    parsed.entries.push_back(std::move(e));
  }
  frame = std::move(parsed);
  ++frames_;
  return true;
}

void restore(const LogEntry& entry, Blackboard::Entry& target) {
  if (entry.type != target.type->name) {
    throw std::runtime_error("log entry '" + entry.name + "' is a '" + entry.type + "', but the pipeline reads a '" +
                             std::string(target.type->name) + "'");
  }
  if (entry.version != static_cast<std::uint32_t>(target.type->version)) {
    throw std::runtime_error("log entry '" + entry.name + "' has " + entry.type + " version " + std::to_string(entry.version) +
                             ", this fovea reads version " + std::to_string(target.type->version));
  }
  std::istringstream in(entry.payload);
  try {
    target.type->loadBinary(target.data.get(), in);
  } catch (const std::exception& e) {
    throw std::runtime_error("log entry '" + entry.name + "' does not parse: " + e.what());
  }
}

}  // namespace fovea
