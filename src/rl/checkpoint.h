#pragma once
// The checkpoint file format: versioned, self-describing, checksummed, written atomically.
//
// Layout (little-endian):
//   magic "SBCKPT\r\n" (8 bytes) | u32 format version | u32 record count |
//   records: u32 name length, name, u8 type, u64 element count, payload |
//   u32 CRC-32 (IEEE 802.3, reflected 0xEDB88320) of every byte before it.
// Types: strings (u32 length + bytes each), i64, u64, f64 (IEEE-754 bit patterns, so doubles
// round-trip exactly). The trailing CRC-32 is part of every version of the format.
//
// Reading checks, in order: size, magic, checksum (truncation and corruption), format version
// (newer than this build's is refused), then the record structure. Every failure throws
// InputError "<file>: field '<name>': <problem>".
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace sb::rl {

inline constexpr uint32_t kCheckpointFormatVersion = 1;

// CRC-32 (IEEE), as zlib's crc32().
uint32_t Crc32(std::string_view bytes);

class CheckpointWriter {
 public:
  void PutString(const std::string& name, const std::string& value);
  void PutStrings(const std::string& name, const std::vector<std::string>& values);
  void PutInt(const std::string& name, int64_t value);
  void PutInts(const std::string& name, const std::vector<int64_t>& values);
  void PutU64s(const std::string& name, const std::vector<uint64_t>& values);
  void PutDouble(const std::string& name, double value);
  void PutDoubles(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& values);
  void PutDoubles(const std::string& name, const std::vector<double>& values);

  // The whole file's bytes (format version `version`, which tests may set).
  std::string Serialize(uint32_t version = kCheckpointFormatVersion) const;
  // Serialize() written through WriteFileAtomic.
  void WriteAtomic(const std::string& path) const;

 private:
  void Begin(const std::string& name, uint8_t type, uint64_t count);

  std::string body_;
  uint32_t count_ = 0;
  std::map<std::string, bool> names_;  // duplicate guard
};

// Throws InputError "<path>: not written: field '<field>' element i is nan after iteration N
// ..." unless every value is finite: a diverged update must not replace the last good
// checkpoint with networks that cannot act.
void RequireFiniteForCheckpoint(const std::string& path, const std::string& field,
                                const Eigen::Ref<const Eigen::VectorXd>& values, int iteration);

class CheckpointReader {
 public:
  // Reads and verifies the file at path.
  static CheckpointReader Open(const std::string& path);
  // Verifies bytes that came from `source` (a path, for messages).
  CheckpointReader(std::string source, std::string bytes);

  const std::string& source() const { return source_; }
  uint32_t version() const { return version_; }
  std::vector<std::string> FieldNames() const;
  // One line per field: "name type[count]", sorted by name (for inspection tools).
  std::string Describe() const;
  bool Has(const std::string& name) const { return fields_.count(name) != 0; }

  // Typed getters; each throws InputError naming the file and field if the field is missing,
  // has another type, or (where expected_count >= 0) another element count.
  std::string GetString(const std::string& name) const;
  std::vector<std::string> GetStrings(const std::string& name) const;
  int64_t GetInt(const std::string& name) const;
  std::vector<int64_t> GetInts(const std::string& name, int64_t expected_count = -1) const;
  std::vector<uint64_t> GetU64s(const std::string& name, int64_t expected_count = -1) const;
  double GetDouble(const std::string& name) const;
  Eigen::VectorXd GetDoubles(const std::string& name, int64_t expected_count = -1) const;
  // GetDoubles for values that must be finite (network parameters): names the first NaN or inf.
  Eigen::VectorXd GetFiniteDoubles(const std::string& name, int64_t expected_count = -1) const;

  // Throws "<file>: field '<name>': value '<actual>': expected '<expected>'" unless equal.
  void ExpectString(const std::string& name, const std::string& expected) const;
  void ExpectStrings(const std::string& name, const std::vector<std::string>& expected) const;
  void ExpectInts(const std::string& name, const std::vector<int64_t>& expected) const;

  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const;

 private:
  struct Field {
    uint8_t type = 0;
    uint64_t count = 0;
    size_t offset = 0;  // payload start in bytes_
    size_t size = 0;    // payload bytes
  };
  const Field& Find(const std::string& name, uint8_t type, int64_t expected_count) const;

  std::string source_;
  std::string bytes_;
  uint32_t version_ = 0;
  std::map<std::string, Field> fields_;
};

}  // namespace sb::rl
