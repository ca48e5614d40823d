// Writing and reading the named arrays of BinaryArchive.h.
#include "BinaryArchive.h"

namespace cloth
{

namespace
{
template <class T>
void writePlain(const std::function<void(const void*, std::size_t)>& sink, const T& value)
{
  sink(&value, sizeof(T));
}
} // namespace

void BinaryArchive::putBytes(const std::string& name, std::size_t elementSize, std::size_t count, const void* data)
{
  Record& r = Records[name];
  r.elementSize = static_cast<std::uint32_t>(elementSize);
  r.count = count;
  const char* first = static_cast<const char*>(data);
  r.bytes.assign(first, first + elementSize * count);
}

const BinaryArchive::Record& BinaryArchive::record(const std::string& name, std::size_t elementSize) const
{
  const auto found = Records.find(name);
  if (found == Records.end())
  {
    throw ArchiveError("the checkpoint has no entry '" + name + "'");
  }
  if (found->second.elementSize != elementSize)
  {
    throw ArchiveError("checkpoint entry '" + name + "' has elements of " +
      std::to_string(found->second.elementSize) + " bytes, this version expects " + std::to_string(elementSize));
  }
  return found->second;
}

void BinaryArchive::write(const std::function<void(const void*, std::size_t)>& sink) const
{
  writePlain<std::uint64_t>(sink, Records.size());
  for (const auto& [name, r] : Records)
  {
    writePlain<std::uint32_t>(sink, static_cast<std::uint32_t>(name.size()));
    sink(name.data(), name.size());
    writePlain<std::uint32_t>(sink, r.elementSize);
    writePlain<std::uint64_t>(sink, r.count);
    sink(r.bytes.data(), r.bytes.size());
  }
}

std::uint64_t BinaryArchive::byteSize() const
{
  std::uint64_t size = sizeof(std::uint64_t);
  for (const auto& [name, r] : Records)
  {
    size += 2 * sizeof(std::uint32_t) + sizeof(std::uint64_t) + name.size() + r.bytes.size();
  }
  return size;
}

BinaryArchive BinaryArchive::read(std::istream& in, const std::string& origin, std::uint64_t maxBytes)
{
  BinaryArchive archive;
  const auto records = readPlainValue<std::uint64_t>(in, origin);
  std::uint64_t total = 0;
  for (std::uint64_t k = 0; k < records; ++k)
  {
    const auto nameLength = readPlainValue<std::uint32_t>(in, origin);
    if (nameLength == 0 || nameLength > 256)
    {
      throw ArchiveError(origin + ": a checkpoint entry has a name of " + std::to_string(nameLength) +
        " bytes (corrupt file)");
    }
    std::string name(nameLength, '\0');
    if (!in.read(&name[0], nameLength))
    {
      throw ArchiveError(origin + ": the checkpoint is cut short (truncated file)");
    }
    Record r;
    r.elementSize = readPlainValue<std::uint32_t>(in, origin);
    r.count = readPlainValue<std::uint64_t>(in, origin);
    if (r.elementSize == 0 || r.count > maxBytes / r.elementSize || total + r.count * r.elementSize > maxBytes)
    {
      throw ArchiveError(origin + ": checkpoint entry '" + name + "' claims more bytes than the file holds (corrupt file)");
    }
    total += r.count * r.elementSize;
    r.bytes.resize(r.count * r.elementSize);
    if (!r.bytes.empty() && !in.read(r.bytes.data(), static_cast<std::streamsize>(r.bytes.size())))
    {
      throw ArchiveError(origin + ": the checkpoint is cut short in entry '" + name + "' (truncated file)");
    }
    archive.Records[name] = std::move(r);
  }
  return archive;
}

} // namespace cloth
