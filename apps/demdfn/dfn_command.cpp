// `demdfn dfn generate | import | stats | export`: fracture networks from the command line.
// The callbacks only parse options and call the library; every bad value throws
// demdfn::Error (printed by main, exit code 1).
#include <fmt/core.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "config/dfn_spec_file.hpp"
#include "core/error.hpp"
#include "dfn/baecher.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/map_crs.hpp"
#include "dfn/mauldon.hpp"
#include "dfn/network_export.hpp"
#include "dfn/placements.hpp"
#include "dfn/statistics.hpp"
#include "dfn/statistics_report.hpp"
#include "dfn/topology.hpp"
#include "dfn/transform.hpp"
#include "dfn_figures/network_figures.hpp"
#include "dfn_generate_options.hpp"
#include "imaging/image_dfn_source.hpp"
#include "io/durable_file.hpp"
#include "option_rules.hpp"

namespace demdfn::cli {
namespace {

std::optional<FractureFormat> format_option(const std::string& name) {
  if (name.empty()) return std::nullopt;
  return parse_fracture_format(name);
}

// A final output: written whole or not at all, and flushed to the disk (io/durable_file.hpp).
void write_text(const std::string& path, const std::string& text) {
  write_file_durably(path, text);
}

// ---------------------------------------------------------------------------------- generate
struct GenerateArgs {
  std::string spec, out;
  std::vector<double> domain, domain_circle;
  EntryOptions entry;  // --kind and the keys of its entry (dfn_generate_options.hpp)
};

void run_generate(const GenerateArgs& a) {
  if (a.spec.empty() == a.entry.kind.empty())
    throw Error(
        "give a spec file (demdfn dfn generate SPEC.toml --out FILE) or --kind "
        "single|double|baecher with its options, not both");
  std::optional<Domain> domain = domain_from_options(a.domain, a.domain_circle);
  std::vector<DfnSpec> specs;
  if (!a.spec.empty()) {
    DfnSpecFile file = parse_dfn_spec_file(a.spec);
    if (!domain) domain = file.domain;
    specs = std::move(file.entries);
    if (a.entry.seed) {
      std::uint64_t k = 0;
      for (auto& s : specs)
        if (s.kind == DfnSpec::Kind::baecher) s.baecher.seed = *a.entry.seed + k++;
    }
  } else {
    specs.push_back(spec_from_options(a.entry));
  }
  if (!domain)
    throw Error(
        "no domain: give --domain x0 y0 x1 y1 or --domain-circle cx cy r (or a [domain] "
        "table in the spec file)");
  // kind = "image" entries run the image pipeline, placed in the domain as in a run.
  const ImageFractureBuilder images = [](const DfnSpec& spec, const Domain& d) {
    return extract_image_entry(spec.image, d).result.dfn;
  };
  const FractureSet set = build_fractures(specs, *domain, images);
  write_fractures(set, a.out);
  fmt::print("wrote {} fractures ({} segments, total length {:.6g}) in {} to {}\n", set.size(),
             set.segment_count(), set.total_length(), domain->describe(), a.out);
}

// ------------------------------------------------------------------------------------ import
struct ImportArgs {
  std::string in, out, format, layer, skip_report;
  std::string flip_y = "auto";
  std::optional<double> scale;
  std::vector<double> offset, fit;
  bool skip_invalid = false;
};

void print_import_report(const ImportReport& r) {
  fmt::print("read {} ({}): {} records -> {} fractures, {} segments", r.source, to_string(r.format),
             r.records, r.fractures, r.segments);
  if (r.skipped) fmt::print(", {} skipped", r.skipped);
  if (r.null_geometries) fmt::print(", {} features without a geometry skipped", r.null_geometries);
  if (r.duplicate_points_removed)
    fmt::print(", {} repeated vertices removed", r.duplicate_points_removed);
  fmt::print("\n");
  if (r.crs) fmt::print("CRS: {}\n", r.crs->describe());
  for (std::size_t k = 0; k < r.skipped_reasons.size() && k < 5; ++k)
    fmt::print("  skipped: {}\n", r.skipped_reasons[k]);
  if (r.skipped > 5) fmt::print("  ... and {} more\n", r.skipped - 5);
  if (r.skipped == 0)
    for (const std::string& why : r.outliers)
      fmt::print("  warning: {} (give --skip-invalid to skip it)\n", why);
}

// Every skipped record with its reason, beside the output unless a file is named.
void write_skip_report(const ImportReport& r, const std::string& named, const std::string& out) {
  if (r.skipped == 0 && r.outliers.empty() && named.empty()) return;
  const std::string path = named.empty() ? out + ".skipped.txt" : named;
  write_text(path, r.skipped_text());
  fmt::print("wrote the {} skipped records{} with their reasons to {}\n", r.skipped,
             r.skipped ? "" : " and the flagged ones", path);
}

ImportOptions import_options(bool skip_invalid, const std::string& layer) {
  ImportOptions opt;
  opt.skip_invalid = skip_invalid;
  opt.layer = layer;
  return opt;
}

void run_import(const ImportArgs& a) {
  const FlipY flip = parse_flip_y(a.flip_y);
  ImportReport rep;
  FractureSet set =
      read_fractures(a.in, format_option(a.format), import_options(a.skip_invalid, a.layer), &rep);
  print_import_report(rep);
  write_skip_report(rep, a.skip_report, a.out);
  CoordinateTransform t;
  t.flip_y = flips(flip, set);
  t.scale = a.scale;
  if (!a.offset.empty()) t.offset = {a.offset[0], a.offset[1]};
  if (!a.fit.empty()) t.fit = std::array<double, 2>{a.fit[0], a.fit[1]};
  if (a.scale && !a.fit.empty()) throw Error("give either --scale or --fit, not both");
  fmt::print("y axis: {} in the file ({}); --flip-y {}: {}\n", to_string(set.y_axis),
             set.y_axis == YAxis::down ? "image pixel coordinates" : "map coordinates",
             to_string(flip), t.flip_y ? "mirrored, y now points up" : "kept as it is");
  TransformReport tr;
  set = transform_fractures(set, t, &tr);
  if (!t.identity())
    fmt::print("transformed: scale {:.6g}, shift ({:.6g}, {:.6g}){}\n", tr.scale, tr.shift.x,
               tr.shift.y, tr.flipped ? ", y flipped" : "");
  write_fractures(set, a.out);
  fmt::print("wrote {} fractures to {}\n", set.size(), a.out);
}

// ------------------------------------------------------------------------------------- stats
struct StatsArgs {
  std::string in, format, json, area_file, layer, network, figures;
  std::vector<double> area, circle_area, circles;
  std::size_t bins = StatisticsOptions{}.length_bins;
  std::size_t orientation_bins = StatisticsOptions{}.orientation_bins;
  std::optional<double> tolerance;
  bool chain = false;
};

// The target area of an area file: its polygons (any format with an area).
Domain area_from_file(const std::string& path, const FractureSet& traces) {
  const FractureSet a = read_fractures(path);
  if (!a.domain)
    throw Error(
        fmt::format("--area-file {}: no Polygon or MultiPolygon feature (the target "
                    "area) in it",
                    path));
  if (traces.crs && a.crs && !same_crs(*traces.crs, *a.crs))
    throw Error(
        fmt::format("--area-file {}: the area is in {} but the traces are in {}; "
                    "reproject one of them",
                    path, a.crs->describe(), traces.crs->describe()));
  if (traces.crs.has_value() != a.crs.has_value())
    fmt::print("note: only the {} name a CRS; the other file is taken to be in the same one\n",
               traces.crs ? "traces" : "area");
  return *a.domain;
}

void run_stats(const StatsArgs& a) {
  if (a.circles.size() % 3 != 0) throw Error("--circle takes three numbers each time: cx cy r");
  std::optional<Domain> area =
      domain_from_options(a.area, a.circle_area, "--area", "--circle-area");
  ImportReport rep;
  const FractureSet set =
      read_fractures(a.in, format_option(a.format), import_options(false, a.layer), &rep);
  if (rep.crs) fmt::print("CRS: {}\n", rep.crs->describe());
  StatisticsOptions opt;
  opt.area = area;
  if (!a.area_file.empty()) {
    if (opt.area) throw Error("give one of --area, --circle-area and --area-file");
    opt.area = area_from_file(a.area_file, set);
  }
  opt.length_bins = a.bins;
  opt.orientation_bins = a.orientation_bins;
  if (a.tolerance && !(*a.tolerance >= 0.0)) throw Error("--tolerance must be >= 0");
  opt.node_tolerance = a.tolerance.value_or(-1.0);
  opt.chain = a.chain;
  const DfnStatistics st = compute_statistics(set, opt);
  std::vector<MauldonCircle> circles;
  for (std::size_t k = 0; k + 2 < a.circles.size(); k += 3)
    circles.push_back({{a.circles[k], a.circles[k + 1]}, a.circles[k + 2]});
  const auto est = mauldon_estimates(set, circles, st.area);
  fmt::print("{}", statistics_text(st, est));
  if (!a.json.empty()) {
    write_text(a.json, statistics_json(st, est));
    fmt::print("wrote {}\n", a.json);
  }
  if (!a.figures.empty()) {
    NetworkFigureOptions fo;
    fo.name = std::filesystem::path(a.in).stem().string();
    fo.unit = set.crs ? "m" : "map units";
    const auto files = write_network_figures(set, st, a.figures, fo);
    fmt::print("wrote {} figures to {}\n", files.size(), a.figures);
  }
  if (!a.network.empty()) {
    const auto files = write_network(st.topology, a.network);
    fmt::print("wrote the network (traces, branches, nodes{}) to {}\n",
               st.topology.area ? ", area" : "", files.size() == 1 ? files[0] : a.network);
  }
}

// ------------------------------------------------------------------------------------ export
struct ExportArgs {
  std::string in, out, format, to;
};

void run_export(const ExportArgs& a) {
  const FractureSet set = read_fractures(a.in, format_option(a.format));
  write_fractures(set, a.out, format_option(a.to));
  fmt::print("wrote {} fractures to {}\n", set.size(), a.out);
}

}  // namespace

void add_dfn_commands(CLI::App& app) {
  CLI::App* dfn = app.add_subcommand(
      "dfn", "discrete fracture networks: generate, import, statistics, export, from-image");
  dfn->require_subcommand(1);
  add_dfn_from_image_command(*dfn);
  const std::string formats =
      "csv|fracpaq|geojson|json|shapefile|geopackage|ogr (default: from the extension)";

  auto g = std::make_shared<GenerateArgs>();
  CLI::App* gen = dfn->add_subcommand(
      "generate",
      "generate fractures from a spec file ([domain] + [[dfn]] entries) or options; "
      "the output format follows the extension (.csv, .json, .geojson, .vtp, .txt)");
  gen->add_option("spec", g->spec, "TOML spec file");
  gen->add_option("--out,-o", g->out, "output file")->required();
  gen->add_option("--seed", g->entry.seed,
                  fmt::format("random seed (baecher, default {}; in a spec file entry k gets "
                              "seed + k)",
                              BaecherParams{}.seed))
      ->check(integer(0, std::numeric_limits<std::int64_t>::max(), "random seed"));
  // The numbers' rules are the [domain] table's (domain_from_options).
  gen->add_option("--domain", g->domain, "rectangle x0 y0 x1 y1")
      ->expected(4)
      ->check(number_text());
  gen->add_option("--domain-circle", g->domain_circle, "circle cx cy r")
      ->expected(3)
      ->check(number_text());
  gen->add_option("--kind", g->entry.kind, "single | double | baecher");
  gen->add_option("--set", g->entry.set, "set id of the fractures")
      ->check(integer(std::numeric_limits<std::int32_t>::min(),
                      std::numeric_limits<std::int32_t>::max(), "set id"));
  gen->add_option("--length", g->entry.length,
                  "crack length (single, double, constant baecher length)")
      ->check(number_text());
  gen->add_option("--dip", g->entry.dip,
                  "dip in degrees, counter-clockwise from x (von Mises: mean)")
      ->check(number_text());
  gen->add_option("--centre", g->entry.centre,
                  "centre x y (default: " + entry_key_default("centre") + ")")
      ->expected(2)
      ->check(number_text());
  gen->add_option("--arrangement", g->entry.arrangement, "double: distant | collinear | stacked");
  gen->add_option("--gap", g->entry.gap,
                  "collinear tip gap (default " + entry_key_default("gap") + ")")
      ->check(number_text());
  gen->add_option("--spacing", g->entry.spacing,
                  "stacked normal spacing (default " + entry_key_default("spacing") + ")")
      ->check(number_text());
  gen->add_option("--offset", g->entry.offset,
                  "stacked shift along the crack (default " + entry_key_default("offset") + ")")
      ->check(number_text());
  gen->add_option(
         "--normal-separation", g->entry.normal_separation,
         "distant: normal separation (default " + entry_key_default("normal_separation") + ")")
      ->check(number_text());
  gen->add_option("--along-separation", g->entry.along_separation,
                  "distant: separation along the cracks (default " +
                      entry_key_default("along_separation") + ")")
      ->check(number_text());
  gen->add_option("--count", g->entry.count, "baecher: number of fractures")
      ->check(integer(0, std::numeric_limits<std::int64_t>::max(), "fractures"));
  gen->add_option("--intensity", g->entry.intensity, "baecher: Poisson centres per unit area")
      ->check(number_text());
  gen->add_option("--p20", g->entry.p20, "baecher: P20 target (fractures per unit area)")
      ->check(number_text());
  gen->add_option("--p21", g->entry.p21, "baecher: P21 target (length per unit area)")
      ->check(number_text());
  gen->add_option("--length-dist", g->entry.length_dist,
                  "constant | uniform | exponential | lognormal | power_law (absent: --length is "
                  "a constant length)");
  gen->add_option("--length-min", g->entry.length_min, "uniform/power law min, truncation min")
      ->check(number_text());
  gen->add_option("--length-max", g->entry.length_max, "uniform/power law max, truncation max")
      ->check(number_text());
  gen->add_option("--length-mean", g->entry.length_mean, "exponential/lognormal mean")
      ->check(number_text());
  gen->add_option("--length-sd", g->entry.length_sd, "lognormal standard deviation of the length")
      ->check(number_text());
  gen->add_option("--length-exponent", g->entry.length_exponent, "power law: density ~ L^-a")
      ->check(number_text());
  gen->add_option(
      "--orientation", g->entry.orientation,
      "constant | uniform | von_mises (default: " + entry_key_default("orientation") + ")");
  gen->add_option("--kappa", g->entry.kappa, "von Mises concentration")->check(number_text());
  const OrientationDistribution range{};  // the defaults of the uniform range
  gen->add_option("--dip-min", g->entry.dip_min,
                  fmt::format("uniform orientation min (default {})", range.min_deg))
      ->check(number_text());
  gen->add_option("--dip-max", g->entry.dip_max,
                  fmt::format("uniform orientation max (default {})", range.max_deg))
      ->check(number_text());
  gen->add_option("--margin", g->entry.margin, "centres drawn in the domain grown by this margin")
      ->check(number_text());
  gen->add_flag("--no-truncate", g->entry.no_truncate,
                "keep fractures whole at the domain boundary");
  add_memory_limit_option(gen);
  gen->callback([g] { run_generate(*g); });

  auto im = std::make_shared<ImportArgs>();
  CLI::App* imp = dfn->add_subcommand("import", "read a fracture file, transform it, write it");
  imp->add_option("file", im->in, "input file")->required();
  imp->add_option("--out,-o", im->out, "output file (format from the extension)")->required();
  imp->add_option("--format", im->format, formats);
  imp->add_option("--scale", im->scale, "multiply coordinates by S")->check(positive("factor"));
  imp->add_option("--offset", im->offset, "add X Y after scaling")->expected(2)->check(finite("m"));
  imp->add_option("--fit", im->fit, "fit the bounding box into a W x H sample")
      ->expected(2)
      ->check(positive("m"));
  imp->add_option("--flip-y", im->flip_y,
                  "auto: mirror y for image-like files whose y points down (FracPaQ), keep GIS "
                  "maps; yes; no")
      ->capture_default_str();
  imp->add_flag("--skip-invalid", im->skip_invalid,
                "skip malformed records and list each with its reason (--skip-report)");
  imp->add_option("--skip-report", im->skip_report,
                  "file listing the skipped records (default: OUT.skipped.txt when any)");
  imp->add_option("--layer", im->layer, "GIS sources: read only this layer");
  imp->callback([im] { run_import(*im); });

  auto st = std::make_shared<StatsArgs>();
  CLI::App* sta = dfn->add_subcommand("stats", "statistics of a fracture file");
  sta->add_option("file", st->in, "input file")->required();
  sta->add_option("--format", st->format, formats);
  sta->add_option("--area", st->area, "rectangle x0 y0 x1 y1 (default: domain or bounding box)")
      ->expected(4)
      ->check(number_text());
  sta->add_option("--circle-area", st->circle_area, "circular area cx cy r")
      ->expected(3)
      ->check(number_text());
  sta->add_option("--circle", st->circles, "Mauldon circle cx cy r (repeatable)")
      ->expected(3)
      ->take_all()
      ->check(finite("m"));
  sta->add_option("--bins", st->bins, fmt::format("length histogram bins (default {})", st->bins))
      ->check(integer(1, 100000, "histogram bins"));
  sta->add_option("--orientation-bins", st->orientation_bins,
                  fmt::format("orientation bins over [0, 180) (default {})", st->orientation_bins))
      ->check(integer(1, 100000, "histogram bins"));
  sta->add_option("--area-file", st->area_file,
                  "target area: the Polygon/MultiPolygon features of a file (GeoJSON, .shp, "
                  ".gpkg, ...)");
  sta->add_option("--layer", st->layer, "GIS sources: read the traces of this layer only");
  sta->add_option("--tolerance", st->tolerance,
                  fmt::format("snapping tolerance of the topology (default {} of the map's "
                              "diagonal)",
                              kDefaultRelativeTolerance))
      ->check(non_negative("m"));
  sta->add_flag("--chain", st->chain, "join traces meeting end to end (degree-2 points)");
  sta->add_option("--json", st->json, "write the statistics as JSON");
  sta->add_option("--figures", st->figures,
                  "write the figures (rose diagrams, I-Y-X and branch triangles, length "
                  "distributions with fits, P21 map, the network) to this folder");
  sta->add_option("--network", st->network,
                  "write traces, branches and nodes for QGIS: FILE.gpkg, or a folder of GeoJSON");
  sta->callback([st] { run_stats(*st); });

  auto ex = std::make_shared<ExportArgs>();
  CLI::App* exp = dfn->add_subcommand("export", "convert a fracture file to another format");
  exp->add_option("file", ex->in, "input file")->required();
  exp->add_option("--out,-o", ex->out, "output file")->required();
  exp->add_option("--format", ex->format, formats);
  exp->add_option("--to", ex->to, "output format (default: from the extension of --out)");
  exp->callback([ex] { run_export(*ex); });
}

}  // namespace demdfn::cli
