// The .pvd time series clothsim writes, one frame at a time: each output time's
// cloth as <stem>/<stem>_0_<index>.vtp (the names ParaView's vtkXMLPVDWriter
// gives) and the collection file <stem>.pvd listing the frames written so far.
// clothsim drives the frames itself rather than through vtkXMLPVDWriter's
// WriteAllTimeSteps loop: that loop asks the pipeline to execute again until
// the last frame is written, so a simulation that fails mid-series made it
// re-run the failing step forever. Here a failure stops the series, and the
// frames before it stay listed and readable.
#pragma once

#include <string>
#include <vector>

class vtkPolyData;

namespace clothsim
{

class SeriesWriter
{
public:
  /// The collection file to write (a .pvd path); creates nothing yet.
  explicit SeriesWriter(std::string pvdPath);

  /// Creates the frames' folder; false, with a message, when it cannot.
  bool open();

  /// Writes `frame` as the next frame at `time` (s) and rewrites the collection
  /// file to list it; false, with a message, when either cannot be written.
  bool write(vtkPolyData* frame, double time);

private:
  bool writeCollection() const;

  std::string Path;   // the .pvd
  std::string Folder; // where the frames go, beside it
  std::string Stem;   // the .pvd's name without .pvd
  struct Entry
  {
    double time;
    std::string file; // relative to the .pvd's folder
  };
  std::vector<Entry> Entries;
};

/// Writes `data` as a compressed .vtp at `path`; false, with a message, when
/// it cannot.
bool writePolyData(vtkPolyData* data, const std::string& path);

/// Writes `text` to `path` through a temporary file beside it and a rename, so
/// that a run killed while writing leaves the previous file whole; false, with
/// the reason in `error`, when it cannot.
bool replaceFileAtomically(const std::string& path, const std::string& text, std::string& error);

} // namespace clothsim
