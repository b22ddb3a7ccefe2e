// Measured reflectance: MERL's isotropic BRDF tables (Matusik et al. 2003,
// the .binary format of the MERL BRDF database) and plain CSV samples, as
// the direction pairs and RGB values a fit (brdf/Fit.h), the renderer
// (brdf-render --measured) and the plots read. docs/fitting.md states the
// format and the conventions.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Interpreter.h"
#include <string>
#include <vector>

namespace brdf {

// One measurement: f_r(wi, wo) per channel, directions in the local frame.
struct MeasuredSample {
  Vec3d wi, wo;
  Vec3d rgb;
};

// A MERL table: 90 theta_h x 90 theta_d x 180 phi_d cells per channel,
// indexed as MERL's reference code (BRDFRead.cpp) indexes them: theta_h
// non-linearly (index = 90 sqrt(theta_h / (pi/2))), theta_d and phi_d
// linearly, phi_d over [0, pi) by reciprocity. Values are scaled by
// MERL's per-channel factors 1/1500, 1.15/1500, 1.66/1500 on reading; a
// negative cell is invalid (not measured).
class MerlTable {
public:
  static constexpr int kThetaH = 90, kThetaD = 90, kPhiD = 180;
  static constexpr size_t kCells = size_t(kThetaH) * kThetaD * kPhiD;
  static constexpr double kScale[3] = {1.0 / 1500, 1.15 / 1500, 1.66 / 1500};

  // Reads a .binary file; a wrong header, a short or long file is an
  // error naming the file and what was found.
  static Expected<MerlTable> read(const std::string &path);
  // A table from values already scaled, channel by channel (kCells each).
  explicit MerlTable(std::vector<double> scaled) : values_(std::move(scaled)) {}

  // The cell (theta_h, theta_d, phi_d) the pair falls in, as MERL's
  // lookup finds it; nearest cell, no interpolation.
  static size_t cellIndex(const Vec3d &wi, const Vec3d &wo);
  // The direction pair at the centre of a cell (phi_h = 0): the point the
  // samples of a fit stand at.
  static void cellDirections(size_t cell, Vec3d &wi, Vec3d &wo);

  // f_r at the cell the pair falls in; negative where the cell is invalid.
  Vec3d lookup(const Vec3d &wi, const Vec3d &wo) const;
  // What a renderer shades with: lookup, and 0 below the surface or at an
  // invalid cell.
  Vec3d shade(const Vec3d &wi, const Vec3d &wo) const;
  // Every valid cell whose centre has both directions above the surface.
  std::vector<MeasuredSample> samples() const;
  const std::vector<double> &values() const { return values_; }

private:
  std::vector<double> values_; // 3 x kCells, scaled
};

// Plain samples: lines of nine numbers "wi.x wi.y wi.z wo.x wo.y wo.z r g b"
// (spaces or commas), '#' comments and blank lines skipped; the vectors
// are normalised, and a sample with either below the surface (z <= 0) is
// left out, as a MERL table's cells are. An error names the file and line.
Expected<std::vector<MeasuredSample>> readMeasuredCsv(const std::string &path);

// A .binary file by MERL's format, .csv (or anything else) as CSV.
Expected<std::vector<MeasuredSample>> readMeasuredSamples(const std::string &path);

} // namespace brdf
