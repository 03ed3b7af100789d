#pragma once
// Workshop output of a cam design: a DXF drawing and a CSV of profile
// points, both in millimetres in the cam's own frame (cam centre at the
// origin, orientation as assembled with the roller on the base circle).
#include <string>

#include "problems/cam/cam_design.h"

namespace synth {

// Layers: PROFILE (closed polyline of the cam surface), PITCH (roller-centre
// path), BASE_CIRCLE (circle of the base radius), PIVOTS (points: cam centre
// and follower pivot).
std::string cam_dxf_text(const problems::CamDesign& d);
// The drawing written to `path` (write_file_atomically, option --dxf).
void write_cam_dxf(const std::string& path, const problems::CamDesign& d);
// "x_mm,y_mm" header, one profile point per line.
std::string cam_csv_text(const problems::CamDesign& d);

}  // namespace synth
