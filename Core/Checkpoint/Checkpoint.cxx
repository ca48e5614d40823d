// The checkpoint file of Checkpoint.h: written whole into a temporary file and
// renamed, read back with every field checked before the simulation changes.
#include "Checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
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

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash = 14695981039346656037ULL)
{
  for (const unsigned char c : bytes)
  {
    hash = (hash ^ c) * 1099511628211ULL;
  }
  return hash;
}

template <class T>
void appendPlain(std::string& out, const T& value)
{
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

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

void writeAll(const std::string& path, const std::string& bytes)
{
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
  {
    throw ArchiveError("cannot write the checkpoint " + path + ": " + std::strerror(errno));
  }
  std::size_t done = 0;
  while (done < bytes.size())
  {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR)
    {
      continue;
    }
    if (wrote <= 0)
    {
      const std::string reason = std::strerror(errno);
      ::close(fd);
      std::remove(path.c_str());
      throw ArchiveError("cannot write the checkpoint " + path + ": " + reason);
    }
    done += static_cast<std::size_t>(wrote);
  }
  // On disk before the rename: a crash right after it must not leave an
  // empty file under the checkpoint's name.
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced)
  {
    std::remove(path.c_str());
    throw ArchiveError("cannot write the checkpoint " + path + ": " + std::strerror(errno));
  }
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
  std::ostringstream archiveBytes;
  archive.write(archiveBytes);
  const std::string header = headerText(simulation, configuration);
  const std::string state = archiveBytes.str();
  std::string file(Magic, sizeof(Magic));
  appendPlain(file, CheckpointFormatVersion);
  appendPlain(file, ByteOrderMark);
  appendPlain<std::uint64_t>(file, header.size());
  file += header;
  appendPlain<std::uint64_t>(file, state.size());
  file += state;
  appendPlain(file, fnv1a(state, fnv1a(header)));

  const std::string temporary = path + ".partial";
  writeAll(temporary, file);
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
