// Named arrays of plain values, written and read back byte for byte: what a
// checkpoint (Checkpoint.h) is made of. Each part of the simulation puts what
// it carries from one step to the next under its own names, and gets it back
// from a resumed run; a value read back is the same double, bit for bit, so a
// resumed run can continue exactly where the written one was.
//
// Layout of write(), little-endian as the machine's own (the checkpoint's
// header records the byte order and refuses another):
//   uint64 record count, then per record, in name order:
//     uint32 name length, the name's bytes,
//     uint32 element size in bytes, uint64 element count, the elements' bytes.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <istream>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace cloth
{

/// A checkpoint that cannot be read or does not fit the run: the message says
/// what is missing or what differs.
class ArchiveError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// One plain value read from `in`; ArchiveError saying that `origin` is cut
/// short when the stream ends first.
template <class T>
T readPlainValue(std::istream& in, const std::string& origin)
{
  static_assert(std::is_trivially_copyable<T>::value, "plain values only");
  T value{};
  if (!in.read(reinterpret_cast<char*>(&value), sizeof(T)))
  {
    throw ArchiveError(origin + ": the checkpoint is cut short (truncated file)");
  }
  return value;
}

class BinaryArchive
{
public:
  template <class T>
  void put(const std::string& name, const std::vector<T>& values)
  {
    static_assert(std::is_trivially_copyable<T>::value, "an archive holds plain values only");
    putBytes(name, sizeof(T), values.size(), values.data());
  }

  template <class T>
  void putValue(const std::string& name, const T& value)
  {
    static_assert(std::is_trivially_copyable<T>::value, "an archive holds plain values only");
    putBytes(name, sizeof(T), 1, &value);
  }

  /// The array `name` into `values`; ArchiveError when it is missing or its
  /// elements are not of T's size.
  template <class T>
  void get(const std::string& name, std::vector<T>& values) const
  {
    static_assert(std::is_trivially_copyable<T>::value, "an archive holds plain values only");
    const Record& r = record(name, sizeof(T));
    values.resize(r.count);
    if (r.count > 0)
    {
      std::memcpy(values.data(), r.bytes.data(), r.bytes.size());
    }
  }

  template <class T>
  void getValue(const std::string& name, T& value) const
  {
    std::vector<T> one;
    get(name, one);
    if (one.size() != 1)
    {
      throw ArchiveError("checkpoint entry '" + name + "' holds " + std::to_string(one.size()) + " values, not one");
    }
    value = one[0];
  }

  bool has(const std::string& name) const { return Records.count(name) > 0; }

  /// Hands the layout above to `sink(bytes, size)` piece by piece, the
  /// arrays straight from where they are held (no copy of the whole).
  void write(const std::function<void(const void*, std::size_t)>& sink) const;
  /// The number of bytes write() hands over.
  std::uint64_t byteSize() const;
  /// Reads what write() wrote; ArchiveError naming `origin` when it is cut
  /// short or malformed. Entries are bounded by `maxBytes` in all, so a corrupt
  /// count cannot ask for more memory than the file could hold.
  static BinaryArchive read(std::istream& in, const std::string& origin, std::uint64_t maxBytes);

private:
  struct Record
  {
    std::uint32_t elementSize = 0;
    std::uint64_t count = 0;
    std::vector<char> bytes;
  };
  void putBytes(const std::string& name, std::size_t elementSize, std::size_t count, const void* data);
  const Record& record(const std::string& name, std::size_t elementSize) const;

  std::map<std::string, Record> Records;
};

} // namespace cloth
