// The frame-by-frame .pvd writer of ClothsimSeries.h.
#include "ClothsimSeries.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

namespace clothsim
{

namespace
{
/// `text` as an XML attribute value.
std::string xmlAttribute(const std::string& text)
{
  std::string escaped;
  for (const char c : text)
  {
    switch (c)
    {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\t': escaped += "&#9;"; break;
      case '\n': escaped += "&#10;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}
} // namespace

SeriesWriter::SeriesWriter(std::string pvdPath)
  : Path(std::move(pvdPath))
{
  const std::filesystem::path pvd(Path);
  Stem = pvd.stem().string();
  Folder = (pvd.parent_path() / Stem).string();
}

bool SeriesWriter::open()
{
  std::error_code ec;
  std::filesystem::create_directories(Folder, ec);
  if (ec)
  {
    std::cerr << "clothsim: cannot create " << Folder << ": " << ec.message() << "\n";
    return false;
  }
  return true;
}

bool SeriesWriter::write(vtkPolyData* frame, double time)
{
  const std::string name = Stem + "_0_" + std::to_string(Entries.size()) + ".vtp";
  const std::string file = (std::filesystem::path(Folder) / name).string();
  if (!writePolyData(frame, file))
  {
    return false;
  }
  Entries.push_back({ time, Stem + "/" + name });
  return writeCollection();
}

bool SeriesWriter::writeCollection() const
{
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const Entry& e : Entries)
  {
    // The shortest text that reads back as the same double.
    char time[32];
    const auto end = std::to_chars(time, time + sizeof(time), e.time).ptr;
    xml << "    <DataSet timestep=\"" << std::string(time, end) << "\" part=\"0\" file=\"" << xmlAttribute(e.file) << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  std::string error;
  if (!replaceFileAtomically(Path, xml.str(), error))
  {
    std::cerr << "clothsim: cannot write " << Path << ": " << error << "\n";
    return false;
  }
  return true;
}

bool writePolyData(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() == 0)
  {
    std::cerr << "clothsim: cannot write " << path << "\n";
    return false;
  }
  return true;
}

bool replaceFileAtomically(const std::string& path, const std::string& text, std::string& error)
{
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out)
    {
      error = "cannot write " + temporary;
      std::remove(temporary.c_str());
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec)
  {
    error = "cannot rename " + temporary + ": " + ec.message();
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

} // namespace clothsim
