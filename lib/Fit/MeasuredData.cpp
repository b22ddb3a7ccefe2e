#include "brdf/MeasuredData.h"
#include "brdf/NumberFormat.h"
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>

namespace brdf {

namespace {

constexpr double kPi = std::numbers::pi;

double dot(const Vec3d &a, const Vec3d &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3d normalized(const Vec3d &v) {
  double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}

// v rotated by `angle` about the y axis (MERL's rotate_vector about the
// bi-normal), and about the z axis.
Vec3d rotateY(const Vec3d &v, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  return {v[0] * c + v[2] * s, v[1], v[2] * c - v[0] * s};
}
Vec3d rotateZ(const Vec3d &v, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  return {v[0] * c - v[1] * s, v[0] * s + v[1] * c, v[2]};
}

int clampIndex(double x, int count) { return std::clamp(int(x), 0, count - 1); }

} // namespace

Expected<MerlTable> MerlTable::read(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return failure(path + ": cannot open: " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  int32_t dims[3] = {0, 0, 0};
  if (size < std::streamoff(sizeof dims) || !in.read(reinterpret_cast<char *>(dims), sizeof dims))
    return failure(path + ": not a MERL table: the file is " + std::to_string(size) +
                   " bytes, shorter than the header of three int32 dimensions");
  if (dims[0] != kThetaH || dims[1] != kThetaD || dims[2] != kPhiD)
    return failure(path + ": not a MERL isotropic table: its header gives dimensions " + std::to_string(dims[0]) +
                   "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + ", not 90x90x180");
  const std::streamoff expected = std::streamoff(sizeof dims) + std::streamoff(3 * kCells * sizeof(double));
  if (size != expected) {
    std::streamoff doubles = (size - std::streamoff(sizeof dims)) / std::streamoff(sizeof(double));
    return failure(path + ": expected 90x90x180 doubles per channel (" + std::to_string(3 * kCells) +
                   " in all) after the header, found " + std::to_string(doubles) +
                   ((size - std::streamoff(sizeof dims)) % std::streamoff(sizeof(double)) ? " and some bytes" : "") +
                   (size < expected ? " (truncated)" : " (the file is longer)"));
  }
  std::vector<double> values(3 * kCells);
  if (!in.read(reinterpret_cast<char *>(values.data()), std::streamsize(values.size() * sizeof(double))))
    return failure(path + ": read error");
  for (unsigned c = 0; c < 3; ++c)
    for (size_t i = 0; i < kCells; ++i) {
      double &v = values[c * kCells + i];
      if (!std::isfinite(v))
        return failure(path + ": cell " + std::to_string(i) + " of channel " + std::to_string(c) + " is " +
                       (std::isnan(v) ? "NaN" : "infinite"));
      if (v >= 0)
        v *= kScale[c];
    }
  return MerlTable(std::move(values));
}

size_t MerlTable::cellIndex(const Vec3d &wiIn, const Vec3d &woIn) {
  Vec3d wi = normalized(wiIn), wo = normalized(woIn);
  Vec3d half = normalized({wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]});
  double thetaH = std::acos(std::clamp(half[2], -1.0, 1.0)), phiH = std::atan2(half[1], half[0]);
  Vec3d diff = rotateY(rotateZ(wi, -phiH), -thetaH);
  double thetaD = std::acos(std::clamp(diff[2], -1.0, 1.0)), phiD = std::atan2(diff[1], diff[0]);
  if (phiD < 0)
    phiD += kPi; // reciprocity: the table holds phi_d in [0, pi)
  int h = thetaH <= 0 ? 0 : clampIndex(std::sqrt(thetaH / (kPi / 2)) * kThetaH, kThetaH);
  int d = clampIndex(thetaD / (kPi / 2) * kThetaD, kThetaD);
  int p = clampIndex(phiD / kPi * kPhiD, kPhiD);
  return (size_t(h) * kThetaD + size_t(d)) * kPhiD + size_t(p);
}

void MerlTable::cellDirections(size_t cell, Vec3d &wi, Vec3d &wo) {
  size_t p = cell % kPhiD, d = (cell / kPhiD) % kThetaD, h = cell / (size_t(kPhiD) * kThetaD);
  double u = (double(h) + 0.5) / kThetaH;
  double thetaH = u * u * (kPi / 2), thetaD = (double(d) + 0.5) / kThetaD * (kPi / 2),
         phiD = (double(p) + 0.5) / kPhiD * kPi;
  Vec3d diff = {std::sin(thetaD) * std::cos(phiD), std::sin(thetaD) * std::sin(phiD), std::cos(thetaD)};
  wi = rotateY(diff, thetaH);
  wo = rotateY({-diff[0], -diff[1], diff[2]}, thetaH);
}

Vec3d MerlTable::lookup(const Vec3d &wi, const Vec3d &wo) const {
  size_t i = cellIndex(wi, wo);
  return {values_[i], values_[kCells + i], values_[2 * kCells + i]};
}

Vec3d MerlTable::shade(const Vec3d &wi, const Vec3d &wo) const {
  if (wi[2] <= 0 || wo[2] <= 0)
    return {0, 0, 0};
  Vec3d v = lookup(wi, wo);
  return {std::max(v[0], 0.0), std::max(v[1], 0.0), std::max(v[2], 0.0)};
}

std::vector<MeasuredSample> MerlTable::samples() const {
  std::vector<MeasuredSample> out;
  out.reserve(kCells);
  for (size_t i = 0; i < kCells; ++i) {
    Vec3d rgb = {values_[i], values_[kCells + i], values_[2 * kCells + i]};
    if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0)
      continue;
    MeasuredSample s;
    cellDirections(i, s.wi, s.wo);
    if (s.wi[2] <= 0 || s.wo[2] <= 0)
      continue;
    s.rgb = rgb;
    out.push_back(s);
  }
  return out;
}

Expected<std::vector<MeasuredSample>> readMeasuredCsv(const std::string &path) {
  std::ifstream in(path);
  if (!in)
    return failure(path + ": cannot open: " + std::strerror(errno));
  std::vector<MeasuredSample> out;
  std::string line;
  size_t below = 0;
  for (unsigned number = 1; std::getline(in, line); ++number) {
    std::replace(line.begin(), line.end(), ',', ' ');
    size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    double v[9];
    const char *p = line.c_str() + first, *end = line.c_str() + line.size();
    int count = 0;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r'))
        ++p;
      if (p == end)
        break;
      double x;
      auto r = std::from_chars(p, end, x);
      if (r.ec != std::errc() || (r.ptr != end && *r.ptr != ' ' && *r.ptr != '\t' && *r.ptr != '\r'))
        return failure(path + ":" + std::to_string(number) + ": expected numbers (wi.x wi.y wi.z wo.x wo.y wo.z r g b)");
      if (count < 9)
        v[count] = x;
      ++count;
      p = r.ptr;
    }
    if (count != 9)
      return failure(path + ":" + std::to_string(number) + ": expected 9 numbers (wi.x wi.y wi.z wo.x wo.y wo.z r g b), found " +
                     std::to_string(count));
    MeasuredSample s;
    Vec3d wi = {v[0], v[1], v[2]}, wo = {v[3], v[4], v[5]};
    if (!(dot(wi, wi) > 0) || !(dot(wo, wo) > 0) || !std::isfinite(dot(wi, wi) + dot(wo, wo)))
      return failure(path + ":" + std::to_string(number) + ": a direction is zero or not finite");
    s.wi = normalized(wi);
    s.wo = normalized(wo);
    s.rgb = {v[6], v[7], v[8]};
    if (!std::isfinite(v[6]) || !std::isfinite(v[7]) || !std::isfinite(v[8]))
      return failure(path + ":" + std::to_string(number) + ": a value is not finite");
    // As a MERL table's cells: f_r is defined above the surface only.
    if (s.wi[2] <= 0 || s.wo[2] <= 0) {
      ++below;
      continue;
    }
    out.push_back(s);
  }
  if (out.empty())
    return failure(path + (below ? ": every sample has a direction below the surface" : ": no samples"));
  return out;
}

Expected<std::vector<MeasuredSample>> readMeasuredSamples(const std::string &path) {
  if (path.size() >= 7 && path.compare(path.size() - 7, 7, ".binary") == 0) {
    Expected<MerlTable> table = MerlTable::read(path);
    if (!table)
      return failure(table.error());
    std::vector<MeasuredSample> s = table->samples();
    if (s.empty())
      return failure(path + ": every cell is invalid");
    return s;
  }
  return readMeasuredCsv(path);
}

} // namespace brdf
