// MERL tables (brdf/MeasuredData.h): every cell's centre falls back in its
// own cell under MERL's lookup, the lookup is reciprocal and invariant
// under a turn about N (an isotropic table), and a file written in the
// format reads back with MERL's channel scales.
#include "TestHelpers.h"
#include "brdf/MeasuredData.h"
#include <cstdint>
#include <fstream>
#include <random>

using namespace brdf;

TEST_CASE("merl: each cell's centre is found in its own cell", "[merl]") {
  size_t wrong = 0, checked = 0;
  for (size_t cell = 0; cell < MerlTable::kCells; ++cell) {
    Vec3d wi, wo;
    MerlTable::cellDirections(cell, wi, wo);
    if (wi[2] <= 0 || wo[2] <= 0)
      continue;
    ++checked;
    wrong += MerlTable::cellIndex(wi, wo) != cell;
  }
  CHECK(checked > 500000);
  CHECK(wrong == 0);
}

TEST_CASE("merl: the lookup is reciprocal and isotropic", "[merl]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  auto direction = [&](double phi) {
    double c = 0.05 + 0.9 * u(rng), s = std::sqrt(1 - c * c);
    return Vec3d{s * std::cos(phi), s * std::sin(phi), c};
  };
  auto turned = [](const Vec3d &v, double a) {
    return Vec3d{v[0] * std::cos(a) - v[1] * std::sin(a), v[0] * std::sin(a) + v[1] * std::cos(a), v[2]};
  };
  unsigned differ = 0;
  for (int k = 0; k < 2000; ++k) {
    Vec3d wi = direction(6.283 * u(rng)), wo = direction(6.283 * u(rng));
    size_t cell = MerlTable::cellIndex(wi, wo);
    differ += MerlTable::cellIndex(wo, wi) != cell;
    differ += MerlTable::cellIndex(turned(wi, 1.234), turned(wo, 1.234)) != cell;
  }
  // A pair on a cell's edge may round to its neighbour; no more than that.
  CHECK(differ < 20);
}

TEST_CASE("merl: a written table reads back, scaled; negative cells are invalid", "[merl]") {
  std::string path = (std::filesystem::temp_directory_path() / "brdfc-merl-unit.binary").string();
  {
    std::ofstream out(path, std::ios::binary);
    int32_t dims[3] = {90, 90, 180};
    out.write(reinterpret_cast<const char *>(dims), sizeof dims);
    std::vector<double> values(3 * MerlTable::kCells, 1500.0);
    values[7] = -1; // cell 7, red: invalid
    out.write(reinterpret_cast<const char *>(values.data()), std::streamsize(values.size() * sizeof(double)));
  }
  Expected<MerlTable> table = MerlTable::read(path);
  REQUIRE(table);
  Vec3d wi, wo;
  MerlTable::cellDirections(100000, wi, wo);
  Vec3d v = table->lookup(wi, wo);
  CHECK(v[0] == Approx(1.0));
  CHECK(v[1] == Approx(1.15));
  CHECK(v[2] == Approx(1.66));
  CHECK(table->values()[7] < 0);
  std::vector<MeasuredSample> samples = table->samples();
  for (const MeasuredSample &s : samples)
    CHECK((s.wi[2] > 0 && s.wo[2] > 0));
  std::filesystem::remove(path);
}
