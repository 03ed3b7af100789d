#include "synth/report/cam_drawing.h"

#include <dxflib/dl_dxf.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <iomanip>
#include <memory>
#include <sstream>

#include "common/input_error.h"
#include "common/read_file.h"
#include "synth/io/atomic_file.h"
#include "synth/io/interrupt_cleanup.h"

namespace synth {
namespace {

constexpr double kMm = 1000.0;

void polyline(DL_Dxf& dxf, DL_WriterA& dw, const std::vector<geometry::Point2>& pts, const std::string& layer) {
  dxf.writePolyline(dw, DL_PolylineData(static_cast<int>(pts.size()), 0, 0, 1 /* closed */),
                    DL_Attributes(layer, 256, -1, "BYLAYER", 1.0));
  for (const geometry::Point2& p : pts) dxf.writeVertex(dw, DL_VertexData(p.x * kMm, p.y * kMm, 0.0, 0.0));
  dxf.writePolylineEnd(dw);
}

}  // namespace

std::string cam_dxf_text(const problems::CamDesign& d) {
  // dxflib writes only to a named file: a private temporary, read back.
  std::string tmp = (std::filesystem::temp_directory_path() / "synth-dxf-XXXXXX").string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for the DXF drawing");
  ::close(fd);
  const RemoveOnInterrupt guard(tmp, false);
  struct Remove {
    const std::string& path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{tmp};
  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(tmp.c_str(), DL_Codes::AC1015));
  if (!dw) throw std::runtime_error("cannot write the temporary DXF file " + tmp);
  dxf.writeHeader(*dw);
  dw->dxfString(9, "$INSUNITS");
  dw->dxfInt(70, 4);  // millimetres
  dw->dxfString(9, "$MEASUREMENT");
  dw->dxfInt(70, 1);  // metric
  dw->sectionEnd();
  dw->sectionTables();
  dxf.writeVPort(*dw);
  dw->tableLinetypes(3);
  dxf.writeLinetype(*dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(*dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw->tableEnd();
  const char* layers[] = {"0", "PROFILE", "PITCH", "BASE_CIRCLE", "PIVOTS"};
  const int colours[] = {7, 1, 5, 3, 2};
  dw->tableLayers(5);
  for (int i = 0; i < 5; ++i) {
    dxf.writeLayer(*dw, DL_LayerData(layers[i], 0), DL_Attributes("", colours[i], 0x00ffffff, 0, "CONTINUOUS"));
  }
  dw->tableEnd();
  dw->tableStyle(1);
  dxf.writeStyle(*dw, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw->tableEnd();
  dxf.writeView(*dw);
  dxf.writeUcs(*dw);
  dw->tableAppid(1);
  dxf.writeAppid(*dw, "ACAD");
  dw->tableEnd();
  dxf.writeDimStyle(*dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(*dw);
  dw->tableEnd();
  dw->sectionEnd();
  dw->sectionBlocks();
  dxf.writeBlock(*dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Model_Space");
  dxf.writeBlock(*dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Paper_Space");
  dw->sectionEnd();
  dw->sectionEntities();
  dxf.writeComment(*dw, "synth cam drawing; units: millimetres; cam centre at the origin");
  polyline(dxf, *dw, d.profile, "PROFILE");
  polyline(dxf, *dw, d.pitch_curve, "PITCH");
  dxf.writeCircle(*dw, DL_CircleData(0, 0, 0, d.base_radius * kMm), DL_Attributes("BASE_CIRCLE", 256, -1, "BYLAYER", 1.0));
  dxf.writePoint(*dw, DL_PointData(0, 0, 0), DL_Attributes("PIVOTS", 256, -1, "BYLAYER", 1.0));
  dxf.writePoint(*dw, DL_PointData(-d.center.x * kMm, -d.center.y * kMm, 0), DL_Attributes("PIVOTS", 256, -1, "BYLAYER", 1.0));
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  dw.reset();
  return read_text_file(tmp, "DXF drawing");
}

std::string cam_csv_text(const problems::CamDesign& d) {
  std::ostringstream s;
  s << "x_mm,y_mm\n" << std::setprecision(12);
  for (const geometry::Point2& p : d.profile) s << p.x * kMm << "," << p.y * kMm << "\n";
  return s.str();
}

void write_cam_dxf(const std::string& path, const problems::CamDesign& d) {
  write_file_atomically(path, cam_dxf_text(d), "--dxf");
}

}  // namespace synth
