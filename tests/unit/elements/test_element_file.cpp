// Element files and LAMMPS data files: values read as written; every error names the file
// and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/aligned_vector.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "elements/element_file.hpp"
#include "elements/element_store.hpp"

using namespace floes;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_element_file(text, "ice.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(ElementFile, ReadsCsvAndWhitespaceWithOptionalColumns) {
  const std::string text =
      "# initial floes\n"
      "x, y, r, thickness, snow_depth, kind, vx\n"
      "1.5, 2.5, 0.5, 1.2, 0.1, mobile, 0.25\n"
      "\n"
      "3.0 4.0 0.75 0.8 0.0 fixed -1e-2   # a coast element\n"
      "5,6,1,2,0.3,0,+1\n";
  const ElementFileData d = parse_element_file(text, "ice.csv");
  ASSERT_EQ(d.discs.size(), 3u);
  EXPECT_EQ(d.discs.x[1], 3.0);
  EXPECT_EQ(d.discs.r[1], 0.75);
  EXPECT_EQ(d.columns.thickness[0], 1.2);
  EXPECT_EQ(d.columns.snow_depth[2], 0.3);
  EXPECT_EQ(d.columns.vx[1], -1e-2);
  EXPECT_EQ(d.columns.vx[2], 1.0);
  EXPECT_TRUE(d.columns.vy.empty());
  EXPECT_TRUE(d.columns.area.empty());
  ASSERT_EQ(d.columns.kind.size(), 3u);
  EXPECT_EQ(d.columns.kind[1], ElementKind::Fixed);
  EXPECT_EQ(d.columns.kind[2], ElementKind::Mobile);
}

TEST(ElementFile, ReadsCrlfEndingsAndEmptyFieldsAsFields) {
  const ElementFileData d =
      parse_element_file("x,y,r,thickness\r\n1,2,0.5,1\r\n3,4,0.25,2", "a.csv");
  ASSERT_EQ(d.discs.size(), 2u);
  EXPECT_EQ(d.columns.thickness[0], 1.0);  // not "1\r"
  EXPECT_EQ(d.discs.r[1], 0.25);           // the last line, without a newline
  const std::string e = error_of("x,y,r,thickness\n1,,0.5,1\n");
  EXPECT_NE(e.find("ice.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("column 'y': cannot read ''"), std::string::npos) << e;
}

TEST(ElementFile, ReadsALargeFileWhole) {
  // ~6.5 MB: read in one buffer of huge pages (core/aligned_vector.hpp); every line arrives.
  constexpr int kLines = 200000;
  std::string text = "x y r thickness\n";
  for (int k = 0; k < kLines; ++k)
    text += std::to_string(k) + " " + std::to_string(-k) + " 0.5 1.25 # element\n";
  ASSERT_GT(text.size(), kHugeBlockBytes);
  const std::string path = write_temp("floes_large_elements.txt", text);
  const ElementFileData d = read_element_file(path);
  ASSERT_EQ(d.discs.size(), static_cast<std::size_t>(kLines));
  EXPECT_EQ(d.discs.x[kLines - 1], kLines - 1.0);
  EXPECT_EQ(d.discs.y[kLines - 1], 1.0 - kLines);
  EXPECT_EQ(d.columns.thickness[kLines / 2], 1.25);
  std::remove(path.c_str());
}

TEST(ElementFile, ErrorsNameFileAndLine) {
  std::string e = error_of("# header next\nx, y, r\n1, 2, 3\n");
  EXPECT_NE(e.find("ice.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("'thickness'"), std::string::npos) << e;

  e = error_of("x y r thickness\n1 2 3 1\n1 2x 3 1\n");
  EXPECT_NE(e.find("ice.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("column 'y'"), std::string::npos) << e;
  EXPECT_NE(e.find("'2x'"), std::string::npos) << e;

  e = error_of("x y r thickness\n1 2 3\n");
  EXPECT_NE(e.find("ice.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 4 fields"), std::string::npos) << e;

  e = error_of("x y r thickness colour\n");
  EXPECT_NE(e.find("ice.csv:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown column 'colour'"), std::string::npos) << e;

  e = error_of("x y r thickness\n1 2 0 1\n");
  EXPECT_NE(e.find("ice.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("radius must be positive"), std::string::npos) << e;

  e = error_of("x y r thickness kind\n1 2 1 1 floating\n");
  EXPECT_NE(e.find("ice.csv:2:"), std::string::npos) << e;

  e = error_of("x y r thickness\n1 2 nan 1\n");
  EXPECT_NE(e.find("ice.csv:2:"), std::string::npos) << e;

  try {
    read_element_file("/nonexistent/dir/elements.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/dir/elements.csv"), std::string::npos);
  }
}

TEST(ElementFile, BuildsElementsThroughConfig) {
  const std::string path = write_temp("floes_elements_test.csv",
                                      "x,y,r,thickness,area\n"
                                      "10,10,4,1.0,60\n"
                                      "20,10,4,2.0,70\n");
  Schema schema;
  declare_packing_config(schema);
  Config cfg(schema);
  cfg.set_override("packing.kind=file");
  cfg.set_override("packing.file=" + path);
  Domain d{0, 30, 0, 20, false, false};
  ElementStore store;
  const InitialElements res = build_initial_elements(cfg, d, {}, store);
  ASSERT_EQ(store.size(), 2u);
  EXPECT_EQ(store.ice_area[0], 60.0);
  EXPECT_EQ(store.ice_volume[1], 140.0);
  ASSERT_EQ(res.edges.size(), 1u);
  EXPECT_NEAR(res.edges[0].length, 20.0, 1e-12);  // the bisector x = 15 across the domain
  std::remove(path.c_str());

  // An element outside the closed domain: the error names the file and the element.
  const std::string out =
      write_temp("floes_elements_out.csv", "x y r thickness\n10 10 1 1\n40 10 1 1\n");
  cfg.set_override("packing.file=" + out);
  ElementStore store2;
  try {
    build_initial_elements(cfg, d, {}, store2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(out), std::string::npos) << m;
    EXPECT_NE(m.find("element 1"), std::string::npos) << m;
  }
  std::remove(out.c_str());
}

TEST(LammpsData, ReadsSphereAtomsAndVelocities) {
  const std::string path = write_temp("floes_test.data",
                                      "LAMMPS data file via write_data\n"
                                      "\n"
                                      "3 atoms\n"
                                      "1 atom types\n"
                                      "\n"
                                      "0 10 xlo xhi\n"
                                      "-2 8 ylo yhi\n"
                                      "-0.5 0.5 zlo zhi\n"
                                      "\n"
                                      "Atoms # sphere\n"
                                      "\n"
                                      "3 1 1.1 1.27 5.5 6.5 0 0 0 0\n"
                                      "1 1 0.9 1.27 1.0 2.0 0 1 0 0\n"
                                      "2 1 1.0 1.27 3.0 4.0 0\n"
                                      "\n"
                                      "Velocities\n"
                                      "\n"
                                      "1 0.1 0.2 0 0 0 0.3\n"
                                      "3 -0.1 -0.2 0 0 0 0\n");
  const LammpsData d = read_lammps_data(path);
  ASSERT_EQ(d.discs.size(), 3u);
  EXPECT_EQ(d.id[0], 1);
  EXPECT_EQ(d.discs.r[0], 0.45);
  EXPECT_EQ(d.discs.x[2], 5.5);
  EXPECT_EQ(d.vx[0], 0.1);
  EXPECT_EQ(d.omega[0], 0.3);
  EXPECT_EQ(d.vy[1], 0.0);
  EXPECT_EQ(d.vy[2], -0.2);
  EXPECT_EQ(d.ylo, -2);
  EXPECT_EQ(d.xhi, 10);
  std::remove(path.c_str());

  const std::string bad = write_temp("floes_bad.data",
                                     "title\n\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n\n"
                                     "Atoms # sphere\n\n1 1 0.5 1 0.2 0.2 0\n2 1 0.5 1 0.7\n");
  try {
    read_lammps_data(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":10:"), std::string::npos) << e.what();
  }
  std::remove(bad.c_str());
}

TEST(ElementFile, WriteThenReadIsExact) {
  Packing p;
  p.push(1.0 / 3.0, 2.0e5 + 1e-7, 0.1234567890123456789);
  p.push(-5.5, 6.25, 1e-3);
  ElementColumns c;
  c.vx = {0.1, -0.2};
  c.kind = {ElementKind::Mobile, ElementKind::Fixed};
  const std::string path = write_temp("floes_roundtrip.csv", "");
  write_element_file(path, p, c, 1.75);
  const ElementFileData d = read_element_file(path);
  EXPECT_EQ(d.discs.x, p.x);
  EXPECT_EQ(d.discs.y, p.y);
  EXPECT_EQ(d.discs.r, p.r);
  EXPECT_EQ(d.columns.thickness, (std::vector<double>{1.75, 1.75}));
  EXPECT_EQ(d.columns.vx, c.vx);
  EXPECT_TRUE(d.columns.vy.empty());
  EXPECT_EQ(d.columns.kind, c.kind);
  std::remove(path.c_str());
}

TEST(LammpsData, BuildsElementsThroughConfig) {
  const std::string path = write_temp("floes_cfg.data",
                                      "LAMMPS data file\n\n2 atoms\n1 atom types\n\n"
                                      "0 4 xlo xhi\n0 2 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
                                      "Atoms # sphere\n\n"
                                      "2 1 1.0 1.27 3.0 1.0 0 0 0 0\n"
                                      "1 1 1.0 1.27 1.0 1.0 0 0 0 0\n\n"
                                      "Velocities\n\n1 0.5 0 0 0 0 0\n2 0 -0.5 0 0 0 0\n");
  Schema schema;
  declare_packing_config(schema);
  Config cfg(schema);
  cfg.set_override("packing.kind=lammps");
  cfg.set_override("packing.file=" + path);
  cfg.set_override("ice.thickness=2");
  Domain d{0, 4, 0, 2, true, true};
  ElementStore store;
  const InitialElements res = build_initial_elements(cfg, d, {}, store);
  ASSERT_EQ(store.size(), 2u);
  EXPECT_EQ(store.x[0], 1.0);  // atom id 1 first
  EXPECT_EQ(store.vx[0], 0.5);
  EXPECT_EQ(store.vy[1], -0.5);
  EXPECT_NEAR(store.ice_area[0], 4.0, 1e-12);  // half of the 4 x 2 periodic box
  EXPECT_NEAR(store.ice_volume[1], 8.0, 1e-12);
  ASSERT_EQ(res.edges.size(), 1u);
  EXPECT_NEAR(res.edges[0].length, 4.0, 1e-12);  // two edges of 2 (periodic in x), summed
  std::remove(path.c_str());
}
