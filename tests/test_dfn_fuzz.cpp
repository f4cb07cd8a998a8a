// Mutation fuzzing of the fracture readers and the [[dfn]] parser: thousands of randomly
// damaged inputs must each either parse or throw demdfn::Error (never crash, never another
// exception type). Run under the asan preset, this also checks memory safety.
#include <gtest/gtest.h>

#include <string>

#include "config/dfn_spec_file.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture_io.hpp"

namespace demdfn {
namespace {

std::string mutate(const std::string& s, Rng& rng) {
  static const char alphabet[] = "0123456789.,-+eE \t\r\n#[]{}\":=x_aNnIi";
  std::string m = s;
  const int edits = 1 + static_cast<int>(rng.uniform() * 4);
  for (int e = 0; e < edits && !m.empty(); ++e) {
    const auto at = static_cast<std::size_t>(rng.uniform() * static_cast<double>(m.size()));
    const char c = alphabet[static_cast<std::size_t>(rng.uniform() * (sizeof(alphabet) - 1))];
    switch (static_cast<int>(rng.uniform() * 5)) {
      case 0:
        m[at] = c;
        break;
      case 1:
        m.insert(m.begin() + static_cast<std::ptrdiff_t>(at), c);
        break;
      case 2:
        m.erase(at, 1 + static_cast<std::size_t>(rng.uniform() * 8));
        break;
      case 3:
        m.resize(at);
        break;
      default:
        m[at] = static_cast<char>(rng.next_u64() & 0xff);
        break;
    }
  }
  return m;
}

template <class Parse>
void fuzz(const std::string& seed_input, Parse parse, std::uint64_t seed, int rounds,
          bool expect_rejections = true) {
  Rng rng(seed);
  int accepted = 0, rejected = 0;
  for (int r = 0; r < rounds; ++r) {
    const std::string input = mutate(seed_input, rng);
    try {
      parse(input);
      ++accepted;
    } catch (const Error&) {
      ++rejected;
    } catch (const std::exception& e) {
      FAIL() << "not a demdfn::Error: " << e.what() << "\ninput:\n" << input;
    }
  }
  if (expect_rejections) {
    EXPECT_GT(rejected, 0);
  }
  EXPECT_GT(accepted, 0);
}

TEST(DfnFuzz, FractureReadersOnlyThrowDemdfnErrors) {
  FractureSet s;
  s.domain = Domain::rectangle(0, 0, 10, 10);
  for (int k = 0; k < 4; ++k) {
    Fracture f;
    f.id = k;
    f.set = k % 2;
    f.aperture = 0.001 * (k + 1);
    f.points = {Vec2{k * 1.5, 2.0}, Vec2{k * 1.5 + 1, 3.5}, Vec2{k * 1.5 + 2, 2.5}};
    s.fractures.push_back(f);
  }
  for (FractureFormat f : {FractureFormat::csv, FractureFormat::fracpaq, FractureFormat::geojson,
                           FractureFormat::json}) {
    const std::string text = format_fractures(s, f);
    for (bool skip : {false, true}) {
      ImportOptions o;
      o.skip_invalid = skip;
      fuzz(
          text, [&](const std::string& in) { parse_fractures(in, f, "fuzz", o); },
          static_cast<std::uint64_t>(f) * 10 + skip, 1500,
          /* line-based readers skip every bad record */ !skip || f == FractureFormat::geojson ||
              f == FractureFormat::json);
    }
  }
}

TEST(DfnFuzz, SpecParserOnlyThrowsDemdfnErrors) {
  const std::string spec = R"([domain]
rectangle = [0, 0, 0.1, 0.1]
[[dfn]]
kind = "double"
arrangement = "stacked"
length = 0.03
spacing = 0.005
[[dfn]]
kind = "baecher"
count = 20
length = { distribution = "power_law", exponent = 2.2, min = 0.002, max = 0.05 }
[[dfn.sets]]
weight = 1
orientation = { distribution = "von_mises", mean = 30, kappa = 10 }
)";
  const Domain d = Domain::rectangle(0, 0, 0.1, 0.1);
  fuzz(
      spec,
      [&](const std::string& in) {
        const DfnSpecFile f = parse_dfn_spec_document(in, "fuzz.toml");
        // Build the entries that stay small (a mutated count may ask for millions).
        for (const DfnSpec& e : f.entries)
          if (e.kind != DfnSpec::Kind::baecher ||
              (e.baecher.stop == BaecherParams::Stop::count && e.baecher.count <= 1000))
            build_fractures(e, f.domain.value_or(d));
      },
      77, 1500);
}

}  // namespace
}  // namespace demdfn
