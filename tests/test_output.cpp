// Output writers: CSV tables read back exactly, the JSON summary, and VTK files read by a
// real VTK reader (tests/python/read_vtk.py with the system python3-vtk9).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_writer.hpp"
#include "measure/contact_counting.hpp"
#include "output/model_summary.hpp"
#include "output/model_vtk.hpp"
#include "output/state_tables.hpp"
#include "solver/model.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::path(DEMDFN_TEST_OUTPUT) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << p;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A CSV reader with RFC 4180 quoting, independent of the writer.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  const std::string& at(std::size_t row, const std::string& name) const {
    return rows.at(row).at(col(name));
  }
  // strtod, not stod: stod rejects subnormal numbers (ERANGE) although they read exactly.
  double num(std::size_t row, const std::string& name) const {
    const std::string& s = at(row, name);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    EXPECT_TRUE(!s.empty() && end == s.c_str() + s.size()) << "not a number: " << s;
    return v;
  }
  long long integer(std::size_t row, const std::string& name) const {
    std::size_t used = 0;
    const std::string& s = at(row, name);
    const long long v = std::stoll(s, &used);
    EXPECT_EQ(used, s.size()) << "not an integer: " << s;
    return v;
  }
};

Table read_csv(const fs::path& p) {
  const std::string text = read_text(p);
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c == '"' && k + 1 < text.size() && text[k + 1] == '"') {
        field += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
    } else if (c == '\n') {
      record.push_back(field);
      records.push_back(record);
      record.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  EXPECT_FALSE(quoted) << p << ": unterminated quote";
  EXPECT_TRUE(field.empty() && record.empty() && !any) << p << ": no newline after last row";
  Table t;
  if (!records.empty()) {
    t.header = records.front();
    t.rows.assign(records.begin() + 1, records.end());
  }
  for (const auto& r : t.rows) EXPECT_EQ(r.size(), t.header.size()) << p;
  return t;
}

// A few hexagonally placed disks, bonded by hand, with one bond of each failed state, one
// removed (joint) link, a platen touching two disks, a second platen, a grip and two cracks.
Model test_model() {
  Model m;
  const double r = 0.5e-3;
  m.particles.add(0.0, 0.0, r, 2650, 1.0);
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    m.particles.add(2 * r * std::cos(a), 2 * r * std::sin(a), r, 2650, 1.0);
  }
  m.particles.x[1] = 0.999e-3;    // overlaps P0 and P2 after their bonds broke
  m.particles.x[4] = -0.9995e-3;  // overlaps P0 across the removed link (joint contact)
  auto& P = m.particles;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const double s = static_cast<double>(p);
    P.vx[p] = (s + 1) / 3.0 * 1e-3;
    P.vy[p] = -s / 7.0;
    P.omega[p] = 0.1 * s + 1.0 / 3.0;
    P.theta[p] = 0.01 * s - std::numbers::pi;
    P.fx[p] = 1e-9 * (s + 0.5);
    P.fy[p] = -std::numbers::e * 1e3 * s;
  }
  P.fixed[6] = kFixAll;
  P.group[6] = 0;
  // Bonds made when the disks just touched (rest length r_a + r_b): a pair whose bond is gone
  // then touches exactly when the disks overlap (Model::touch_distance).
  auto bond = [&](int a, int b) {
    const double d = P.radius[a] + P.radius[b];
    const double rb = 0.5e-3;
    m.bonds.add(a, b, d, 1e7 + a, 4e6 + b, 3.0, 2 * rb, rb, 2.0 / 3.0 * rb * rb * rb,
                20e6 + a * 1e5, 40e6 + b * 1e5);
  };
  for (int k = 1; k <= 6; ++k) bond(0, k);          // bonds 0..5: spokes
  for (int k = 1; k <= 6; ++k) bond(k, k % 6 + 1);  // bonds 6..11: rim
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    m.bonds.fn[k] = 1.5e3 * static_cast<double>(k) + 1.0 / 3.0;
    m.bonds.fs[k] = -0.1 * static_cast<double>(k);
    m.bonds.moment[k] = 1e-4 / (static_cast<double>(k) + 1.0);
  }
  m.bonds.state[0] = BondState::broken_tension;  // 0-1
  m.bonds.state[6] = BondState::broken_shear;    // 1-2
  m.bonds.state[3] = BondState::removed;         // 0-4: a fracture crossed it
  for (std::size_t k : {0, 3, 6}) m.bonds.fn[k] = m.bonds.fs[k] = m.bonds.moment[k] = 0.0;
  m.bonds.build_incidence(P.size());
  m.joints.assign({Model::pair_key(0, 4)});
  P.type[0] = P.type[4] = ParticleType::joint;

  Wall bottom;
  bottom.name = "bottom, \"lower\" platen";
  bottom.p1 = {-2e-3, -1.3e-3};
  bottom.p2 = {2e-3, -1.3e-3};
  bottom.velocity = {0.0, 0.05};
  bottom.force = {1.25, -3.0e2 / 7.0};
  bottom.work_done = 1e-6 / 3.0;
  Wall top;
  top.name = "top";
  top.p1 = {-2e-3, 5e-3};
  top.p2 = {2e-3, 5e-3};
  top.velocity = {0.0, -0.05};
  m.walls = {bottom, top};
  Grip grip;
  grip.name = "band";
  grip.vx = 0.0;
  grip.vy = 0.01;
  grip.force_x = 0.5;
  grip.force_y = -2.0 / 3.0;
  grip.work_done = 1e-9;
  m.grips = {grip};

  CrackEvent c1;
  c1.step = 100;
  c1.time = 1e-6;
  c1.x = 0.5e-3 / 3.0;
  c1.y = 1e-9;
  c1.bond = 0;
  c1.mode = BondState::broken_tension;
  CrackEvent c2 = c1;
  c2.step = 250;
  c2.time = 2.5e-6;
  c2.x = 0.75e-3;
  c2.y = 0.433e-3;
  c2.bond = 6;
  c2.mode = BondState::broken_shear;
  m.cracks = {c1, c2};

  m.time_step = 1e-8;
  m.step_count = 12345;
  m.time = 1.2345e-4;
  m.skin = 0.05e-3;
  m.rebuild_contacts();
  return m;
}

TEST(CsvWriter, QuotingNumbersAndRowChecks) {
  const fs::path dir = fresh_folder("csv_writer");
  const fs::path p = dir / "t.csv";
  {
    CsvWriter csv(p, {"a", "b", "c"});
    csv.row(0.1, std::numeric_limits<double>::denorm_min(), "plain");
    csv.row(-0.0, 1e300, "with, comma");
    csv.row(std::uint64_t{18446744073709551615u}, std::int32_t{-7}, "say \"hi\"");
    EXPECT_THROW(csv.row(1, 2), Error);  // too few fields
    csv.close();
    EXPECT_EQ(csv.rows_written(), 3u);
  }
  EXPECT_EQ(read_text(p),
            "a,b,c\n0.1,5e-324,plain\n-0,1e+300,\"with, comma\"\n"
            "18446744073709551615,-7,\"say \"\"hi\"\"\"\n");
  const Table t = read_csv(p);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.at(1, "c"), "with, comma");
  EXPECT_EQ(t.at(2, "c"), "say \"hi\"");
  EXPECT_EQ(t.num(0, "b"), std::numeric_limits<double>::denorm_min());
}

TEST(CsvWriter, UnwritablePathNamesTheFile) {
  const fs::path p = fs::path(DEMDFN_TEST_OUTPUT) / "no-such-folder" / "x.csv";
  try {
    CsvWriter csv(p, {"a"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  try {
    write_json(p.parent_path() / "s.json", json::object());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
  }
  Model m = test_model();
  EXPECT_THROW(write_particles_csv(p, m, {}), Error);  // one count per particle needed
  EXPECT_THROW(write_bonds_csv(p, m), Error);
}

TEST(StateTables, ParticlesBondsCracksWallsGripsReadBackExactly) {
  const fs::path dir = fresh_folder("state_tables");
  const Model m = test_model();
  const std::vector<std::int32_t> counts = contact_counts(m);
  write_particles_csv(dir / "particles.csv", m, counts);
  write_bonds_csv(dir / "bonds.csv", m);
  write_cracks_csv(dir / "cracks.csv", m);
  write_walls_csv(dir / "walls.csv", m);
  write_grips_csv(dir / "grips.csv", m);

  const auto& P = m.particles;
  const Table pt = read_csv(dir / "particles.csv");
  EXPECT_EQ(pt.header, (std::vector<std::string>{"id", "x", "y", "r", "vx", "vy", "omega", "theta",
                                                 "fx", "fy", "contacts", "type", "fixed"}));
  ASSERT_EQ(pt.rows.size(), P.size());
  for (std::size_t p = 0; p < P.size(); ++p) {
    EXPECT_EQ(pt.integer(p, "id"), static_cast<long long>(p));
    EXPECT_EQ(pt.num(p, "x"), P.x[p]);
    EXPECT_EQ(pt.num(p, "y"), P.y[p]);
    EXPECT_EQ(pt.num(p, "r"), P.radius[p]);
    EXPECT_EQ(pt.num(p, "vx"), P.vx[p]);
    EXPECT_EQ(pt.num(p, "vy"), P.vy[p]);
    EXPECT_EQ(pt.num(p, "omega"), P.omega[p]);
    EXPECT_EQ(pt.num(p, "theta"), P.theta[p]);
    EXPECT_EQ(pt.num(p, "fx"), P.fx[p]);
    EXPECT_EQ(pt.num(p, "fy"), P.fy[p]);
    EXPECT_EQ(pt.integer(p, "contacts"), counts[p]);
    EXPECT_EQ(pt.integer(p, "type"), p == 0 || p == 4 ? 2 : 1);
    EXPECT_EQ(pt.integer(p, "fixed"), p == 6 ? kFixAll : 0);
  }
  // The paper rule on this model: P0 keeps four intact spokes (0-1 broke, 0-4 was removed)
  // and touches P1; P1 keeps its rim bond to P6 and touches P0 and P2; P4's contact with P0
  // is a joint contact and does not count.
  EXPECT_EQ(counts, (std::vector<std::int32_t>{5, 3, 3, 3, 2, 3, 3}));

  const auto& B = m.bonds;
  const Table bt = read_csv(dir / "bonds.csv");
  EXPECT_EQ(bt.header, (std::vector<std::string>{"id", "i", "j", "state", "fn", "fs", "moment",
                                                 "kn", "ks", "tensile_strength", "cohesion"}));
  ASSERT_EQ(bt.rows.size(), B.size());
  for (std::size_t k = 0; k < B.size(); ++k) {
    EXPECT_EQ(bt.integer(k, "id"), static_cast<long long>(k));
    EXPECT_EQ(bt.integer(k, "i"), B.i[k]);
    EXPECT_EQ(bt.integer(k, "j"), B.j[k]);
    EXPECT_EQ(bt.at(k, "state"), to_string(B.state[k]));
    EXPECT_EQ(bt.num(k, "fn"), B.fn[k]);
    EXPECT_EQ(bt.num(k, "fs"), B.fs[k]);
    EXPECT_EQ(bt.num(k, "moment"), B.moment[k]);
    EXPECT_EQ(bt.num(k, "kn"), B.kn[k]);
    EXPECT_EQ(bt.num(k, "ks"), B.ks[k]);
    EXPECT_EQ(bt.num(k, "tensile_strength"), B.tensile_strength[k]);
    EXPECT_EQ(bt.num(k, "cohesion"), B.cohesion[k]);
  }
  EXPECT_EQ(bt.at(0, "state"), "broken_tension");
  EXPECT_EQ(bt.at(6, "state"), "broken_shear");
  EXPECT_EQ(bt.at(3, "state"), "removed");
  EXPECT_EQ(bt.at(1, "state"), "intact");

  const Table ct = read_csv(dir / "cracks.csv");
  EXPECT_EQ(ct.header, (std::vector<std::string>{"step", "time", "x", "y", "bond", "mode"}));
  ASSERT_EQ(ct.rows.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const CrackEvent& e = m.cracks[k];
    EXPECT_EQ(ct.integer(k, "step"), static_cast<long long>(e.step));
    EXPECT_EQ(ct.num(k, "time"), e.time);
    EXPECT_EQ(ct.num(k, "x"), e.x);
    EXPECT_EQ(ct.num(k, "y"), e.y);
    EXPECT_EQ(ct.integer(k, "bond"), e.bond);
    EXPECT_EQ(ct.at(k, "mode"), to_string(e.mode));
  }

  const Table wt = read_csv(dir / "walls.csv");
  EXPECT_EQ(wt.header, (std::vector<std::string>{"name", "x1", "y1", "x2", "y2", "vx", "vy",
                                                 "force_x", "force_y", "work"}));
  ASSERT_EQ(wt.rows.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const Wall& w = m.walls[k];
    EXPECT_EQ(wt.at(k, "name"), w.name);
    EXPECT_EQ(wt.num(k, "x1"), w.p1.x);
    EXPECT_EQ(wt.num(k, "y1"), w.p1.y);
    EXPECT_EQ(wt.num(k, "x2"), w.p2.x);
    EXPECT_EQ(wt.num(k, "y2"), w.p2.y);
    EXPECT_EQ(wt.num(k, "vx"), w.velocity.x);
    EXPECT_EQ(wt.num(k, "vy"), w.velocity.y);
    EXPECT_EQ(wt.num(k, "force_x"), w.force.x);
    EXPECT_EQ(wt.num(k, "force_y"), w.force.y);
    EXPECT_EQ(wt.num(k, "work"), w.work_done);
  }

  const Table gt = read_csv(dir / "grips.csv");
  EXPECT_EQ(gt.header,
            (std::vector<std::string>{"name", "vx", "vy", "force_x", "force_y", "work"}));
  ASSERT_EQ(gt.rows.size(), 1u);
  EXPECT_EQ(gt.at(0, "name"), "band");
  EXPECT_EQ(gt.num(0, "vy"), 0.01);
  EXPECT_EQ(gt.num(0, "force_y"), -2.0 / 3.0);
  EXPECT_EQ(gt.num(0, "work"), 1e-9);
}

TEST(Summary, HeadlineNumbersAndFileRoundTrip) {
  const fs::path dir = fresh_folder("summary");
  const Model m = test_model();
  const json s = model_summary(m);
  EXPECT_EQ(s.at("particles"), 7);
  EXPECT_EQ(s.at("particles_joint"), 2);
  EXPECT_EQ(s.at("particles_fixed"), 1);
  EXPECT_EQ(s.at("bonds"), 12);
  EXPECT_EQ(s.at("bonds_intact"), 9);
  EXPECT_EQ(s.at("bonds_broken_tension"), 1);
  EXPECT_EQ(s.at("bonds_broken_shear"), 1);
  EXPECT_EQ(s.at("bonds_removed"), 1);
  EXPECT_EQ(s.at("joint_pairs"), 1);
  std::size_t regular = 0, joint = 0;
  for (const TouchingPair& t : touching_pairs(m))
    (t.kind == ContactKind::joint ? joint : regular)++;
  EXPECT_EQ(regular, 2u);  // 0-1 and 1-2, whose bonds broke
  EXPECT_EQ(joint, 1u);    // 0-4 across the removed link
  EXPECT_EQ(s.at("contacts_touching"), regular);
  EXPECT_EQ(s.at("contacts_touching_joint"), joint);
  EXPECT_EQ(s.at("wall_contacts_touching"), 2);  // P5 and P6 on the bottom platen
  EXPECT_EQ(s.at("time_step_s"), 1e-8);
  EXPECT_EQ(s.at("steps"), 12345);
  EXPECT_EQ(s.at("time_s"), 1.2345e-4);
  const EnergyLedger e = m.energy();
  const json& je = s.at("energy");
  EXPECT_EQ(je.at("kinetic_j"), e.kinetic);
  EXPECT_EQ(je.at("bond_strain_j"), e.bond_strain);
  EXPECT_EQ(je.at("contact_strain_j"), e.contact_strain);
  EXPECT_EQ(je.at("damping_dissipated_j"), e.damping_dissipated);
  EXPECT_EQ(je.at("friction_dissipated_j"), e.friction_dissipated);
  EXPECT_EQ(je.at("bond_break_released_j"), e.bond_break_released);
  EXPECT_EQ(je.at("boundary_work_j"), e.boundary_work);
  EXPECT_GT(je.at("kinetic_j").get<double>(), 0.0);
  EXPECT_EQ(s.at("unbalanced_force_ratio"), m.unbalanced_force_ratio());
  ASSERT_EQ(s.at("walls").size(), 2u);
  EXPECT_EQ(s.at("walls")[0].at("name"), m.walls[0].name);
  EXPECT_EQ(s.at("walls")[0].at("force_x_n"), 1.25);
  EXPECT_EQ(s.at("walls")[0].at("force_y_n"), -3.0e2 / 7.0);
  EXPECT_EQ(s.at("walls")[1].at("name"), "top");
  ASSERT_EQ(s.at("grips").size(), 1u);
  EXPECT_EQ(s.at("grips")[0].at("name"), "band");
  EXPECT_EQ(s.at("grips")[0].at("force_y_n"), -2.0 / 3.0);
  EXPECT_EQ(s.at("cracks").at("total"), 2);
  EXPECT_EQ(s.at("cracks").at("tension"), 1);
  EXPECT_EQ(s.at("cracks").at("shear"), 1);

  write_json(dir / "summary.json", s);
  const std::string text = read_text(dir / "summary.json");
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\n  \"particles\": 7"), std::string::npos);  // pretty-printed
  EXPECT_EQ(json::parse(text), s);                                  // doubles round-trip
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
}

// ---- VTK ----------------------------------------------------------------------------------

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  q += '\'';
  return q;
}

// Runs read_vtk.py on the files; fails the test (with the reason) when it cannot.
json read_with_vtk(const fs::path& dir, const std::vector<fs::path>& files) {
  const fs::path script = fs::path(DEMDFN_SOURCE_DIR) / "tests" / "python" / "read_vtk.py";
  const fs::path out = dir / "read_vtk.json", err = dir / "read_vtk.err";
  // (Appended piecewise: "literal" + std::string&& trips a GCC 12 -Wrestrict false positive.)
  std::string cmd = "/usr/bin/python3";
  auto arg = [&cmd](const std::string& text, const char* before = " ") {
    cmd += before;
    cmd += shell_quote(text);
  };
  arg(script.string());
  for (const fs::path& f : files) arg(f.string());
  arg(out.string(), " > ");
  arg(err.string(), " 2> ");
  const int status = std::system(cmd.c_str());
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (rc == 3 || rc == 127) {
    ADD_FAILURE() << "/usr/bin/python3 cannot import vtk: install the Debian package "
                     "python3-vtk9 (apt-get install python3-vtk9).\n"
                  << read_text(err);
    return {};
  }
  const std::string text = read_text(out);
  EXPECT_EQ(rc, 0) << "read_vtk.py exited with " << rc << "\n" << read_text(err) << text;
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "read_vtk.py printed no JSON (" << e.what() << "):\n"
                  << text << read_text(err);
    return {};
  }
}

std::vector<double> values(const json& file, const char* section, const std::string& name) {
  return file.at(section).at(name).at("values").get<std::vector<double>>();
}

TEST(VtkWriter, ModelFramesReadByVtk) {
  const fs::path dir = fresh_folder("vtk_model");
  Model m = test_model();
  PvdSeries series(dir);
  const std::vector<std::int32_t> counts0 = contact_counts(m);
  const VtkFrameFiles f0 = write_vtk_frame(dir, m, counts0, series);
  // A second frame later in time, with moved disks.
  m.step_count += 100;
  m.time += 1e-6;
  const double x3_first = m.particles.x[3];
  m.particles.x[3] += 1e-7;
  m.walls[0].force.y = 7.5;
  const std::vector<std::int32_t> counts1 = contact_counts(m);
  const VtkFrameFiles f1 = write_vtk_frame(dir, m, counts1, series);
  EXPECT_EQ(f0.particles, dir / "vtk" / "particles_000012345.vtu");
  EXPECT_EQ(f1.bonds, dir / "vtk" / "bonds_000012445.vtp");
  EXPECT_EQ(series.streams(),
            (std::vector<std::string>{"bonds", "contacts", "particles", "walls"}));
  ASSERT_EQ(series.entries("particles").size(), 2u);
  EXPECT_EQ(series.entries("particles")[1].file, "vtk/particles_000012445.vtu");

  const json all =
      read_with_vtk(dir, {f1.particles, f1.bonds, f1.contacts, f1.walls, dir / "particles.pvd",
                          dir / "bonds.pvd", dir / "walls.pvd", dir / "contacts.pvd"});
  ASSERT_TRUE(all.contains("files"));
  const json& files = all.at("files");
  for (const auto& [name, file] : files.items()) EXPECT_EQ(file.at("errors"), "") << name;

  // Particles
  const auto& P = m.particles;
  const std::size_t n = P.size();
  const json& pv = files.at(f1.particles.string());
  EXPECT_EQ(pv.at("kind"), "UnstructuredGrid");
  EXPECT_EQ(pv.at("points"), n);
  EXPECT_EQ(pv.at("cells"), n);
  EXPECT_EQ(pv.at("cell_types"), std::vector<int>(n, 1));  // VTK_VERTEX
  std::vector<std::string> names;
  for (const auto& [name, arr] : pv.at("point_arrays").items()) names.push_back(name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"contacts", "fixed", "force", "id", "omega", "radius",
                                             "theta", "type", "velocity"}));
  const auto xyz = pv.at("coordinates").get<std::vector<double>>();
  const auto vel = values(pv, "point_arrays", "velocity");
  const auto force = values(pv, "point_arrays", "force");
  ASSERT_EQ(xyz.size(), 3 * n);
  ASSERT_EQ(vel.size(), 3 * n);
  EXPECT_EQ(pv.at("point_arrays").at("velocity").at("components"), 3);
  EXPECT_EQ(pv.at("point_arrays").at("radius").at("type"), "double");
  for (std::size_t p = 0; p < n; ++p) {
    EXPECT_EQ(xyz[3 * p], P.x[p]);
    EXPECT_EQ(xyz[3 * p + 1], P.y[p]);
    EXPECT_EQ(xyz[3 * p + 2], 0.0);
    EXPECT_EQ(vel[3 * p], P.vx[p]);
    EXPECT_EQ(vel[3 * p + 1], P.vy[p]);
    EXPECT_EQ(force[3 * p], P.fx[p]);
    EXPECT_EQ(force[3 * p + 1], P.fy[p]);
    EXPECT_EQ(force[3 * p + 2], 0.0);
  }
  auto plain = [](const Column<double>& c) { return std::vector<double>(c.begin(), c.end()); };
  EXPECT_EQ(values(pv, "point_arrays", "radius"), plain(P.radius));
  EXPECT_EQ(values(pv, "point_arrays", "omega"), plain(P.omega));
  EXPECT_EQ(values(pv, "point_arrays", "theta"), plain(P.theta));
  EXPECT_EQ(pv.at("point_arrays").at("contacts").at("values").get<std::vector<std::int32_t>>(),
            counts1);
  EXPECT_EQ(pv.at("point_arrays").at("type").at("values").get<std::vector<int>>(),
            (std::vector<int>{2, 1, 1, 1, 2, 1, 1}));
  EXPECT_EQ(pv.at("point_arrays").at("fixed").at("values").get<std::vector<int>>(),
            (std::vector<int>{0, 0, 0, 0, 0, 0, kFixAll}));
  EXPECT_EQ(pv.at("point_arrays").at("id").at("values").get<std::vector<int>>(),
            (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));

  // Bonds: points are the particle centres, line k joins bond k's particles.
  const auto& B = m.bonds;
  const json& bv = files.at(f1.bonds.string());
  EXPECT_EQ(bv.at("kind"), "PolyData");
  EXPECT_EQ(bv.at("points"), n);
  EXPECT_EQ(bv.at("cells"), B.size());
  EXPECT_EQ(bv.at("coordinates").get<std::vector<double>>(), xyz);
  for (std::size_t k = 0; k < B.size(); ++k) {
    EXPECT_EQ(bv.at("cell_types")[k], 3);  // VTK_LINE
    EXPECT_EQ(bv.at("cell_points")[k], (std::vector<int>{B.i[k], B.j[k]}));
  }
  EXPECT_EQ(bv.at("cell_arrays").at("state").at("values").get<std::vector<int>>(),
            (std::vector<int>{1, 0, 0, 3, 0, 0, 2, 0, 0, 0, 0, 0}));
  EXPECT_EQ(values(bv, "cell_arrays", "fn"), plain(B.fn));
  EXPECT_EQ(values(bv, "cell_arrays", "fs"), plain(B.fs));
  EXPECT_EQ(values(bv, "cell_arrays", "moment"), plain(B.moment));
  EXPECT_EQ(bv.at("cell_arrays").at("id").at("tuples"), B.size());

  // Contacts: the touching unbonded pairs.
  const json& cv = files.at(f1.contacts.string());
  const auto pairs = touching_pairs(m);
  EXPECT_EQ(cv.at("cells"), pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_EQ(cv.at("cell_points")[k], (std::vector<int>{pairs[k].i, pairs[k].j}));
    EXPECT_EQ(cv.at("cell_arrays").at("kind").at("values")[k], static_cast<int>(pairs[k].kind));
    EXPECT_EQ(cv.at("cell_arrays").at("overlap").at("values")[k], pairs[k].overlap);
  }

  // Walls
  const json& wv = files.at(f1.walls.string());
  EXPECT_EQ(wv.at("points"), 4);
  EXPECT_EQ(wv.at("cells"), 2);
  EXPECT_EQ(
      wv.at("coordinates").get<std::vector<double>>(),
      (std::vector<double>{-2e-3, -1.3e-3, 0, 2e-3, -1.3e-3, 0, -2e-3, 5e-3, 0, 2e-3, 5e-3, 0}));
  EXPECT_EQ(values(wv, "cell_arrays", "force"), (std::vector<double>{1.25, 7.5, 0, 0, 0, 0}));
  EXPECT_EQ(values(wv, "cell_arrays", "velocity"), (std::vector<double>{0, 0.05, 0, 0, -0.05, 0}));
  EXPECT_EQ(values(wv, "cell_arrays", "work"), (std::vector<double>{1e-6 / 3.0, 0.0}));

  // Series: two frames each, relative paths, times exact, each file readable.
  const json& ps = files.at((dir / "particles.pvd").string());
  EXPECT_EQ(ps.at("kind"), "Collection");
  ASSERT_EQ(ps.at("datasets").size(), 2u);
  EXPECT_EQ(ps.at("datasets")[0].at("timestep"), 1.2345e-4);
  EXPECT_EQ(ps.at("datasets")[1].at("timestep"), 1.2345e-4 + 1e-6);
  EXPECT_EQ(ps.at("datasets")[0].at("file"), "vtk/particles_000012345.vtu");
  EXPECT_EQ(ps.at("datasets")[1].at("file"), "vtk/particles_000012445.vtu");
  EXPECT_EQ(ps.at("datasets")[0].at("data").at("points"), n);
  // Each frame holds its own positions.
  EXPECT_EQ(ps.at("datasets")[0].at("data").at("coordinates")[9], x3_first);
  EXPECT_EQ(ps.at("datasets")[1].at("data").at("coordinates")[9], P.x[3]);
  EXPECT_NE(x3_first, P.x[3]);
  const json& bs = files.at((dir / "bonds.pvd").string());
  ASSERT_EQ(bs.at("datasets").size(), 2u);
  EXPECT_EQ(bs.at("datasets")[1].at("data").at("cells"), B.size());
  EXPECT_EQ(files.at((dir / "walls.pvd").string()).at("datasets").size(), 2u);
  EXPECT_EQ(files.at((dir / "contacts.pvd").string()).at("datasets").size(), 2u);
}

TEST(VtkWriter, GenericBuildersImageAndEmptyDatasets) {
  const fs::path dir = fresh_folder("vtk_generic");
  // An image: 4 x 3 points (a coordination map at window centres) with 3 x 2 pixel cells.
  VtkImage img(4, 3, -1.5, 0.25, 0.5, 1.0 / 3.0);
  std::vector<double> value(12);
  for (std::size_t k = 0; k < 12; ++k) value[k] = 6.0 - static_cast<double>(k) / 7.0;
  img.point_data.add("value", value);
  img.point_data.add("members", std::vector<std::int32_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
  img.cell_data.add("flag", std::vector<std::uint8_t>{0, 1, 0, 1, 1, 0});
  EXPECT_EQ(img.cell_count(), 6u);
  img.write(dir / "map.vti");

  // A polyline (a fracture trace) and a segment, with point and cell data.
  VtkPolyLines lines;
  const std::size_t a = lines.add_point(0, 0), b = lines.add_point(1, 0.5),
                    c = lines.add_point(2, 0);
  lines.add_polyline({a, b, c});
  lines.add_segment({0, -1}, {2, -1});
  lines.point_data.add("aperture", std::vector<double>{1e-4, 2e-4, 3e-4, 0, 0});
  lines.cell_data.add("fracture", std::vector<std::int64_t>{7, 8});
  lines.write(dir / "traces.vtp");
  EXPECT_THROW(lines.add_polyline({a}), Error);
  EXPECT_THROW(lines.add_line(a, 99), Error);

  // Empty datasets: a model without bonds, walls or particles.
  Model empty;
  write_bonds_vtp(dir / "no_bonds.vtp", empty);
  write_particles_vtu(dir / "no_particles.vtu", empty, {});
  write_walls_vtp(dir / "no_walls.vtp", empty);
  PvdSeries series(dir / "frame");
  const VtkFrameFiles frame = write_vtk_frame(dir / "frame", empty, {}, series);
  EXPECT_TRUE(frame.walls.empty());  // no walls, no walls stream
  EXPECT_EQ(series.streams(), (std::vector<std::string>{"bonds", "contacts", "particles"}));
  EXPECT_TRUE(fs::exists(dir / "frame" / "particles.pvd"));
  EXPECT_FALSE(fs::exists(dir / "frame" / "walls.pvd"));

  const json all = read_with_vtk(dir, {dir / "map.vti", dir / "traces.vtp", dir / "no_bonds.vtp",
                                       dir / "no_particles.vtu", dir / "no_walls.vtp"});
  ASSERT_TRUE(all.contains("files"));
  const json& files = all.at("files");
  for (const auto& [name, file] : files.items()) EXPECT_EQ(file.at("errors"), "") << name;
  const json& im = files.at((dir / "map.vti").string());
  EXPECT_EQ(im.at("kind"), "ImageData");
  EXPECT_EQ(im.at("dimensions"), (std::vector<int>{4, 3, 1}));
  EXPECT_EQ(im.at("origin"), (std::vector<double>{-1.5, 0.25, 0.0}));
  EXPECT_EQ(im.at("spacing"), (std::vector<double>{0.5, 1.0 / 3.0, 1.0}));
  EXPECT_EQ(im.at("points"), 12);
  EXPECT_EQ(im.at("cells"), 6);
  EXPECT_EQ(values(im, "point_arrays", "value"), value);
  EXPECT_EQ(im.at("point_arrays").at("members").at("type"), "int");
  EXPECT_EQ(im.at("cell_arrays").at("flag").at("values").get<std::vector<int>>(),
            (std::vector<int>{0, 1, 0, 1, 1, 0}));
  const json& tr = files.at((dir / "traces.vtp").string());
  EXPECT_EQ(tr.at("points"), 5);
  EXPECT_EQ(tr.at("cells"), 2);
  EXPECT_EQ(tr.at("cell_types"), (std::vector<int>{4, 3}));  // VTK_POLY_LINE, VTK_LINE
  EXPECT_EQ(tr.at("cell_points")[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(tr.at("cell_points")[1], (std::vector<int>{3, 4}));
  EXPECT_EQ(values(tr, "point_arrays", "aperture"), (std::vector<double>{1e-4, 2e-4, 3e-4, 0, 0}));
  EXPECT_EQ(tr.at("cell_arrays").at("fracture").at("values"), (std::vector<int>{7, 8}));
  EXPECT_EQ(files.at((dir / "no_bonds.vtp").string()).at("cells"), 0);
  EXPECT_EQ(files.at((dir / "no_particles.vtu").string()).at("points"), 0);
  EXPECT_EQ(files.at((dir / "no_walls.vtp").string()).at("cells"), 0);
}

TEST(VtkWriter, BadArraysAndNonFiniteValuesAreErrors) {
  const fs::path dir = fresh_folder("vtk_errors");
  VtkArrays arrays;
  arrays.add("a", std::vector<double>{1, 2, 3});
  EXPECT_THROW(arrays.add("a", std::vector<double>{1}), Error);        // duplicate
  EXPECT_THROW(arrays.add("", std::vector<double>{1}), Error);         // unnamed
  EXPECT_THROW(arrays.add("v", std::vector<double>{1, 2}, 3), Error);  // not whole tuples
  EXPECT_THROW(arrays.add_vector("w", std::vector<double>{1, 2}, std::vector<double>{1}),
               Error);  // unequal columns

  VtkPoints pts;
  pts.add_point(0, 0);
  pts.add_point(1, 1);
  pts.point_data.add("x", std::vector<double>{1, 2, 3});  // 3 tuples for 2 points
  EXPECT_THROW(pts.write(dir / "bad.vtu"), Error);

  VtkPoints nan_pts;
  nan_pts.add_point(0, std::numeric_limits<double>::quiet_NaN());
  try {
    nan_pts.write(dir / "nan.vtu");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nan.vtu"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "nan.vtu"));
  EXPECT_THROW(VtkImage(0, 3, 0, 0, 1, 1), Error);
  EXPECT_THROW(VtkImage(2, 3, 0, 0, 0, 1), Error);
  EXPECT_THROW(write_particles_vtu(fs::path(DEMDFN_TEST_OUTPUT) / "no-such-folder" / "p.vtu",
                                   test_model(), contact_counts(test_model())),
               Error);
}

TEST(PvdSeries, RelativePathsAndReplacedEntries) {
  const fs::path dir = fresh_folder("pvd");
  PvdSeries s(dir);
  s.add("particles", 0.0, dir / "vtk" / "p0.vtu");
  s.add("particles", 0.5, dir / "vtk" / "p1.vtu");
  s.add("particles", 0.25, dir / "vtk" / "p0.vtu");  // same file: time replaced
  s.add("fractures", 0.0, dir / "dfn.vtp");
  s.add("image", 1.0, dir.parent_path() / "elsewhere" / "x.vti");
  ASSERT_EQ(s.entries("particles").size(), 2u);
  EXPECT_EQ(s.entries("particles")[0].time, 0.25);
  EXPECT_EQ(s.entries("particles")[0].file, "vtk/p0.vtu");
  EXPECT_EQ(s.entries("fractures")[0].file, "dfn.vtp");
  EXPECT_EQ(s.entries("image")[0].file, "../elsewhere/x.vti");
  EXPECT_TRUE(s.entries("none").empty());
  s.write();
  const std::string text = read_text(dir / "particles.pvd");
  EXPECT_NE(text.find("<DataSet timestep=\"0.25\" group=\"\" part=\"0\" file=\"vtk/p0.vtu\" />"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("timestep=\"0.5\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "fractures.pvd"));
  EXPECT_TRUE(fs::exists(dir / "image.pvd"));
}

}  // namespace
}  // namespace demdfn
