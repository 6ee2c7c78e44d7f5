#include "rl/checkpoint.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>

#include "common/atomic_file.h"
#include "common/error.h"

namespace sb::rl {

static_assert(std::endian::native == std::endian::little, "checkpoints assume little-endian");

namespace {

constexpr char kMagic[8] = {'S', 'B', 'C', 'K', 'P', 'T', '\r', '\n'};
constexpr size_t kHeaderSize = 16;  // magic, version, record count
constexpr size_t kTrailerSize = 4;  // CRC-32

enum Type : uint8_t { kString = 1, kI64 = 2, kU64 = 3, kF64 = 4 };

const char* TypeName(uint8_t t) {
  switch (t) {
    case kString:
      return "strings";
    case kI64:
      return "int64";
    case kU64:
      return "uint64";
    case kF64:
      return "float64";
  }
  return "unknown";
}

constexpr std::array<uint32_t, 256> MakeCrcTable() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr std::array<uint32_t, 256> kCrcTable = MakeCrcTable();

template <class T>
void Append(std::string* out, T value) {
  char buf[sizeof(T)];
  std::memcpy(buf, &value, sizeof(T));
  out->append(buf, sizeof(T));
}

template <class T>
T Load(const std::string& bytes, size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  return value;
}

}  // namespace

uint32_t Crc32(std::string_view bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) c = kCrcTable[(c ^ b) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// ---- writer ----

void CheckpointWriter::Begin(const std::string& name, uint8_t type, uint64_t count) {
  SB_CHECK(!name.empty() && names_.emplace(name, true).second,
           "checkpoint field '" << name << "' written twice or unnamed");
  Append<uint32_t>(&body_, static_cast<uint32_t>(name.size()));
  body_ += name;
  Append<uint8_t>(&body_, type);
  Append<uint64_t>(&body_, count);
  ++count_;
}

void CheckpointWriter::PutString(const std::string& name, const std::string& value) {
  PutStrings(name, {value});
}

void CheckpointWriter::PutStrings(const std::string& name, const std::vector<std::string>& values) {
  Begin(name, kString, values.size());
  for (const std::string& s : values) {
    Append<uint32_t>(&body_, static_cast<uint32_t>(s.size()));
    body_ += s;
  }
}

void CheckpointWriter::PutInt(const std::string& name, int64_t value) { PutInts(name, {value}); }

void CheckpointWriter::PutInts(const std::string& name, const std::vector<int64_t>& values) {
  Begin(name, kI64, values.size());
  for (int64_t v : values) Append<int64_t>(&body_, v);
}

void CheckpointWriter::PutU64s(const std::string& name, const std::vector<uint64_t>& values) {
  Begin(name, kU64, values.size());
  for (uint64_t v : values) Append<uint64_t>(&body_, v);
}

void CheckpointWriter::PutDouble(const std::string& name, double value) {
  PutDoubles(name, std::vector<double>{value});
}

void CheckpointWriter::PutDoubles(const std::string& name,
                                  const Eigen::Ref<const Eigen::VectorXd>& values) {
  Begin(name, kF64, static_cast<uint64_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) Append<double>(&body_, values[i]);
}

void CheckpointWriter::PutDoubles(const std::string& name, const std::vector<double>& values) {
  Begin(name, kF64, values.size());
  for (double v : values) Append<double>(&body_, v);
}

std::string CheckpointWriter::Serialize(uint32_t version) const {
  std::string out(kMagic, sizeof(kMagic));
  Append<uint32_t>(&out, version);
  Append<uint32_t>(&out, count_);
  out += body_;
  Append<uint32_t>(&out, Crc32(out));
  return out;
}

void CheckpointWriter::WriteAtomic(const std::string& path) const {
  WriteFileAtomic(path, Serialize());
}

// ---- reader ----

CheckpointReader CheckpointReader::Open(const std::string& path) {
  return CheckpointReader(path, ReadFile(path));
}

void CheckpointReader::Fail(const std::string& field, const std::string& problem) const {
  throw InputError(source_ + ": field '" + field + "': " + problem);
}

CheckpointReader::CheckpointReader(std::string source, std::string bytes)
    : source_(std::move(source)), bytes_(std::move(bytes)) {
  if (bytes_.size() < kHeaderSize + kTrailerSize)
    Fail("header", "file is truncated (" + std::to_string(bytes_.size()) + " bytes)");
  if (std::memcmp(bytes_.data(), kMagic, sizeof(kMagic)) != 0)
    Fail("magic", "not a skillbridge checkpoint");
  const size_t body_end = bytes_.size() - kTrailerSize;
  const uint32_t stored = Load<uint32_t>(bytes_, body_end);
  const uint32_t computed = Crc32(std::string_view(bytes_).substr(0, body_end));
  if (stored != computed) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "stored CRC-32 %08x, computed %08x", stored, computed);
    Fail("checksum", std::string("file is truncated or corrupted (") + buf + ")");
  }
  version_ = Load<uint32_t>(bytes_, 8);
  if (version_ > kCheckpointFormatVersion || version_ == 0)
    Fail("format_version", "value '" + std::to_string(version_) +
                               "': this build reads versions 1 to " +
                               std::to_string(kCheckpointFormatVersion) +
                               (version_ ? " (written by a newer skillbridge)" : ""));
  const uint32_t records = Load<uint32_t>(bytes_, 12);
  size_t at = kHeaderSize;
  const auto need = [&](size_t n, const std::string& field) {
    if (n > body_end - at) Fail(field, "record runs past the end of the file");
  };
  for (uint32_t k = 0; k < records; ++k) {
    const std::string where = "record " + std::to_string(k);
    need(4, where);
    const uint32_t name_len = Load<uint32_t>(bytes_, at);
    at += 4;
    need(name_len, where);
    const std::string name = bytes_.substr(at, name_len);
    at += name_len;
    need(9, name);
    Field f;
    f.type = Load<uint8_t>(bytes_, at);
    f.count = Load<uint64_t>(bytes_, at + 1);
    at += 9;
    f.offset = at;
    if (f.type == kString) {
      for (uint64_t i = 0; i < f.count; ++i) {
        need(4, name);
        const uint32_t len = Load<uint32_t>(bytes_, at);
        at += 4;
        need(len, name);
        at += len;
      }
    } else if (f.type == kI64 || f.type == kU64 || f.type == kF64) {
      if (f.count > (body_end - at) / 8) Fail(name, "record runs past the end of the file");
      at += f.count * 8;
    } else {
      Fail(name, "unknown type code " + std::to_string(f.type));
    }
    f.size = at - f.offset;
    if (!fields_.emplace(name, f).second) Fail(name, "appears twice");
  }
  if (at != body_end)
    Fail("trailer", std::to_string(body_end - at) + " unexpected bytes after the last record");
}

std::vector<std::string> CheckpointReader::FieldNames() const {
  std::vector<std::string> out;
  for (const auto& [name, f] : fields_) out.push_back(name);
  return out;
}

std::string CheckpointReader::Describe() const {
  std::string out =
      source_ + ": skillbridge checkpoint, format version " + std::to_string(version_) + "\n";
  for (const auto& [name, f] : fields_)
    out += "  " + name + " " + TypeName(f.type) + "[" + std::to_string(f.count) + "]\n";
  return out;
}

const CheckpointReader::Field& CheckpointReader::Find(const std::string& name, uint8_t type,
                                                      int64_t expected_count) const {
  const auto it = fields_.find(name);
  if (it == fields_.end()) Fail(name, "missing");
  const Field& f = it->second;
  if (f.type != type)
    Fail(name, std::string("has type ") + TypeName(f.type) + ", expected " + TypeName(type));
  if (expected_count >= 0 && f.count != static_cast<uint64_t>(expected_count))
    Fail(name,
         "has " + std::to_string(f.count) + " values, expected " + std::to_string(expected_count));
  return f;
}

std::vector<std::string> CheckpointReader::GetStrings(const std::string& name) const {
  const Field& f = Find(name, kString, -1);
  std::vector<std::string> out;
  size_t at = f.offset;
  for (uint64_t i = 0; i < f.count; ++i) {
    const uint32_t len = Load<uint32_t>(bytes_, at);
    out.push_back(bytes_.substr(at + 4, len));
    at += 4 + len;
  }
  return out;
}

std::string CheckpointReader::GetString(const std::string& name) const {
  Find(name, kString, 1);
  return GetStrings(name)[0];
}

namespace {

// `count` values of type T, 8 bytes each from `offset`, into an Out (std::vector, Eigen vector).
template <class T, class Out>
Out LoadArray(const std::string& bytes, size_t offset, uint64_t count) {
  Out out(static_cast<Eigen::Index>(count));
  for (uint64_t i = 0; i < count; ++i) out[i] = Load<T>(bytes, offset + 8 * i);
  return out;
}

}  // namespace

std::vector<int64_t> CheckpointReader::GetInts(const std::string& name,
                                               int64_t expected_count) const {
  const Field& f = Find(name, kI64, expected_count);
  return LoadArray<int64_t, std::vector<int64_t>>(bytes_, f.offset, f.count);
}

int64_t CheckpointReader::GetInt(const std::string& name) const { return GetInts(name, 1)[0]; }

std::vector<uint64_t> CheckpointReader::GetU64s(const std::string& name,
                                                int64_t expected_count) const {
  const Field& f = Find(name, kU64, expected_count);
  return LoadArray<uint64_t, std::vector<uint64_t>>(bytes_, f.offset, f.count);
}

Eigen::VectorXd CheckpointReader::GetDoubles(const std::string& name,
                                             int64_t expected_count) const {
  const Field& f = Find(name, kF64, expected_count);
  return LoadArray<double, Eigen::VectorXd>(bytes_, f.offset, f.count);
}

double CheckpointReader::GetDouble(const std::string& name) const { return GetDoubles(name, 1)[0]; }

void RequireFiniteForCheckpoint(const std::string& path, const std::string& field,
                                const Eigen::Ref<const Eigen::VectorXd>& values, int iteration) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError(path + ": not written: field '" + field + "' element " + std::to_string(i) +
                       " is " + std::to_string(values[i]) + " after iteration " +
                       std::to_string(iteration) +
                       " (a diverged update?); training stops and the previous checkpoint is kept");
}

Eigen::VectorXd CheckpointReader::GetFiniteDoubles(const std::string& name,
                                                   int64_t expected_count) const {
  Eigen::VectorXd out = GetDoubles(name, expected_count);
  for (Eigen::Index i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      Fail(name, "element " + std::to_string(i) + " is " + std::to_string(out[i]) +
                     ": the network's parameters are not finite (a diverged update?)");
  return out;
}

namespace {
template <class T>
std::string Join(const std::vector<T>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ",";
    if constexpr (std::is_same_v<T, std::string>)
      out += v[i];
    else
      out += std::to_string(v[i]);
  }
  return out;
}
}  // namespace

void CheckpointReader::ExpectString(const std::string& name, const std::string& expected) const {
  const std::string actual = GetString(name);
  if (actual != expected) Fail(name, "value '" + actual + "': expected '" + expected + "'");
}

void CheckpointReader::ExpectStrings(const std::string& name,
                                     const std::vector<std::string>& expected) const {
  const std::vector<std::string> actual = GetStrings(name);
  if (actual != expected)
    Fail(name, "value '" + Join(actual) + "': expected '" + Join(expected) + "'");
}

void CheckpointReader::ExpectInts(const std::string& name,
                                  const std::vector<int64_t>& expected) const {
  const std::vector<int64_t> actual = GetInts(name);
  if (actual != expected)
    Fail(name, "value '" + Join(actual) + "': expected '" + Join(expected) + "'");
}

}  // namespace sb::rl
