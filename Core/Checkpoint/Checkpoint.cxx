// The checkpoint file of Checkpoint.h: written whole into a temporary file and
// renamed, read back with every field checked before the simulation changes.
#include "Checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>

namespace cloth
{

namespace
{
constexpr char Magic[8] = { 'C', 'L', 'O', 'T', 'H', 'C', 'K', 'P' };
constexpr std::uint32_t ByteOrderMark = 0x01020304;
constexpr std::uint64_t MaxHeaderBytes = 1 << 20;

constexpr std::uint64_t FnvOffset = 14695981039346656037ULL;

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash)
{
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k)
  {
    hash = (hash ^ bytes[k]) * 1099511628211ULL;
  }
  return hash;
}

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash = FnvOffset)
{
  return fnv1a(bytes.data(), bytes.size(), hash);
}

/// The checkpoint's bytes into a new file: small pieces gathered, large
/// arrays written from where they are, the checksum kept as they pass.
class CheckpointSink
{
public:
  explicit CheckpointSink(const std::string& path)
    : Path(path)
    , File(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644))
  {
    if (File < 0)
    {
      throw ArchiveError("cannot write the checkpoint " + path + ": " + std::strerror(errno));
    }
  }
  ~CheckpointSink()
  {
    if (File >= 0)
    {
      ::close(File);
      std::remove(Path.c_str());
    }
  }

  /// Bytes that count towards the checksum.
  void hashed(const void* data, std::size_t size)
  {
    Hash = fnv1a(data, size, Hash);
    raw(data, size);
  }
  /// Bytes outside it (the leading magic and sizes, the checksum itself).
  void raw(const void* data, std::size_t size)
  {
    const char* bytes = static_cast<const char*>(data);
    if (size < 65536)
    {
      Buffer.append(bytes, size);
      if (Buffer.size() >= 65536)
      {
        flushBuffer();
      }
      return;
    }
    flushBuffer();
    writeOut(bytes, size);
  }
  template <class T>
  void plain(const T& value)
  {
    raw(&value, sizeof(T));
  }
  std::uint64_t hash() const { return Hash; }

  /// Everything on disk (fsync) and the file closed: a crash right after the
  /// rename must not leave an empty file under the checkpoint's name.
  void finish()
  {
    flushBuffer();
    const bool synced = ::fsync(File) == 0;
    const std::string reason = std::strerror(errno);
    const bool closed = ::close(File) == 0;
    File = -1;
    if (!synced || !closed)
    {
      std::remove(Path.c_str());
      throw ArchiveError("cannot write the checkpoint " + Path + ": " + reason);
    }
  }

private:
  void flushBuffer()
  {
    writeOut(Buffer.data(), Buffer.size());
    Buffer.clear();
  }
  void writeOut(const char* bytes, std::size_t size)
  {
    while (size > 0)
    {
      const ssize_t wrote = ::write(File, bytes, size);
      if (wrote < 0 && errno == EINTR)
      {
        continue;
      }
      if (wrote <= 0)
      {
        throw ArchiveError("cannot write the checkpoint " + Path + ": " + std::strerror(errno));
      }
      bytes += wrote;
      size -= static_cast<std::size_t>(wrote);
    }
  }

  std::string Path;
  int File = -1;
  std::string Buffer;
  std::uint64_t Hash = FnvOffset;
};

std::string headerText(const Simulation& simulation, const CheckpointConfiguration& configuration)
{
  std::ostringstream text;
  text.precision(17);
  text << "program = " << checkpointProgram() << "\n"
       << "time = " << simulation.state().time << "\n"
       << "steps = " << simulation.state().stepCount << "\n";
  for (const auto& [key, value] : configuration)
  {
    std::string line = value;
    for (char& c : line)
    {
      c = (c == '\n' || c == '\r') ? ' ' : c;
    }
    text << key << " = " << line << "\n";
  }
  return text.str();
}

/// The file's bytes after the magic, version and byte order, checked.
struct CheckpointFile
{
  std::string header;
  std::string archive;
};

std::string readBlock(std::istream& in, const std::string& path, std::uint64_t maxBytes, const char* what)
{
  const auto length = readPlainValue<std::uint64_t>(in, path);
  if (length > maxBytes)
  {
    throw ArchiveError(path + ": the checkpoint's " + what + " claims " + std::to_string(length) +
      " bytes, more than the file holds (corrupt file)");
  }
  std::string bytes(length, '\0');
  if (length > 0 && !in.read(&bytes[0], static_cast<std::streamsize>(length)))
  {
    throw ArchiveError(path + " is cut short in its " + what + " (truncated file)");
  }
  return bytes;
}

CheckpointFile readFile(const std::string& path, bool wholeFile)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
  {
    throw ArchiveError("cannot open the checkpoint " + path);
  }
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  char magic[sizeof(Magic)] = {};
  if (!in.read(magic, sizeof(magic)) || std::memcmp(magic, Magic, sizeof(Magic)) != 0)
  {
    throw ArchiveError(path + " is not a cloth checkpoint (it does not start with CLOTHCKP)");
  }
  const auto format = readPlainValue<std::uint32_t>(in, path);
  if (format != CheckpointFormatVersion)
  {
    throw ArchiveError(path + " is a checkpoint of format " + std::to_string(format) + "; this version reads format " +
      std::to_string(CheckpointFormatVersion));
  }
  if (readPlainValue<std::uint32_t>(in, path) != ByteOrderMark)
  {
    throw ArchiveError(path + " was written on a machine of the other byte order");
  }
  CheckpointFile file;
  file.header = readBlock(in, path, std::min(size, MaxHeaderBytes), "header");
  if (!wholeFile)
  {
    return file;
  }
  file.archive = readBlock(in, path, size, "state");
  const auto hash = readPlainValue<std::uint64_t>(in, path);
  if (hash != fnv1a(file.archive, fnv1a(file.header)))
  {
    throw ArchiveError(path + " is damaged: its checksum does not match its contents");
  }
  return file;
}

CheckpointHeader parseHeader(const std::string& text, const std::string& path)
{
  CheckpointHeader header;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
  {
    const std::size_t equals = line.find(" = ");
    if (equals == std::string::npos)
    {
      throw ArchiveError(path + ": a header line of the checkpoint is not 'key = value': " + line);
    }
    const std::string key = line.substr(0, equals), value = line.substr(equals + 3);
    if (key == "program")
    {
      header.program = value;
    }
    else if (key == "time")
    {
      header.time = std::strtod(value.c_str(), nullptr);
    }
    else if (key == "steps")
    {
      header.steps = std::strtoll(value.c_str(), nullptr, 10);
    }
    else
    {
      header.configuration.emplace_back(key, value);
    }
  }
  return header;
}

/// Every difference between the checkpoint's configuration and the run's, as
/// one sentence; empty when they agree.
std::string differences(const CheckpointHeader& header, const CheckpointConfiguration& run)
{
  std::ostringstream text;
  if (header.program != checkpointProgram())
  {
    text << "it was written by " << header.program << ", this is " << checkpointProgram() << "; ";
  }
  std::map<std::string, std::string> saved(header.configuration.begin(), header.configuration.end());
  for (const auto& [key, value] : run)
  {
    const auto found = saved.find(key);
    if (found == saved.end())
    {
      text << key << " is not in it (" << value << " here); ";
    }
    else if (found->second != value)
    {
      text << key << " is " << found->second << " there, " << value << " here; ";
    }
  }
  std::string out = text.str();
  if (out.size() >= 2)
  {
    out.resize(out.size() - 2);
  }
  return out;
}
} // namespace

std::string checkpointProgram()
{
  return std::string("ClothSimulation ") + CLOTH_VERSION;
}

void writeCheckpoint(const std::string& path, const Simulation& simulation, const CheckpointConfiguration& configuration)
{
  BinaryArchive archive;
  simulation.save(archive);
  const std::string header = headerText(simulation, configuration);
  const std::string temporary = path + ".partial";
  {
    CheckpointSink file(temporary);
    file.raw(Magic, sizeof(Magic));
    file.plain(CheckpointFormatVersion);
    file.plain(ByteOrderMark);
    file.plain<std::uint64_t>(header.size());
    file.hashed(header.data(), header.size());
    file.plain<std::uint64_t>(archive.byteSize());
    archive.write([&](const void* data, std::size_t size) { file.hashed(data, size); });
    file.plain(file.hash());
    file.finish();
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw ArchiveError("cannot replace the checkpoint " + path + ": " + reason);
  }
}

CheckpointHeader readCheckpointHeader(const std::string& path)
{
  return parseHeader(readFile(path, false).header, path);
}

CheckpointHeader resumeFromCheckpoint(
  const std::string& path, Simulation& simulation, const CheckpointConfiguration& configuration)
{
  const CheckpointFile file = readFile(path, true);
  const CheckpointHeader header = parseHeader(file.header, path);
  const std::string differ = differences(header, configuration);
  if (!differ.empty())
  {
    throw ArchiveError("the checkpoint " + path + " is of another run: " + differ);
  }
  std::istringstream state(file.archive);
  try
  {
    simulation.restore(BinaryArchive::read(state, path, file.archive.size()));
  }
  catch (const ArchiveError& e)
  {
    throw ArchiveError(path + ": " + e.what());
  }
  return header;
}

} // namespace cloth
