// The estimates a command checks before it builds a model (solver/model_estimate.hpp):
// against models actually built, over packings and sizes, and the refusals beyond the limit.
#include <gtest/gtest.h>

#include <string>

#include "core/resources.hpp"
#include "io/binary_stream.hpp"
#include "solver/model.hpp"
#include "solver/model_builder.hpp"
#include "solver/model_estimate.hpp"

namespace demdfn {
namespace {

ModelParams params(PackingParams::Kind kind, double width, double height, double radius) {
  ModelParams p;
  p.sample.width = width;
  p.sample.height = height;
  p.packing.kind = kind;
  p.packing.radius = radius;
  return p;
}

// The counts are upper bounds within 25 % of a built model (disks cut by the boundary are
// not placed), and the bytes cover at least the model's state twice over (the model and a
// checkpoint's copy of it), for every packing and several sizes.
TEST(ResourceEstimates, BoundBuiltModels) {
  for (auto kind : {PackingParams::Kind::hexagonal, PackingParams::Kind::square,
                    PackingParams::Kind::polydisperse}) {
    for (double side : {0.01, 0.017, 0.03}) {
      const ModelParams p = params(kind, side, 0.7 * side, 0.5e-3);
      const ModelEstimate e = estimate_model(p);
      const Model m = build_model(p);
      const double n = static_cast<double>(m.particles.size());
      const double bonds = static_cast<double>(m.bonds.size());
      SCOPED_TRACE(testing::Message() << "kind " << static_cast<int>(kind) << " side " << side);
      EXPECT_GE(e.particles, 0.99 * n);
      EXPECT_LE(e.particles, 1.25 * n);
      EXPECT_GE(e.bonds, 0.9 * bonds);
      EXPECT_LE(e.bonds, 1.5 * bonds + 10.0);
      BinaryWriter w;
      m.save(w);
      EXPECT_GE(e.bytes, 2.0 * static_cast<double>(w.bytes().size()));
    }
  }
}

TEST(ResourceEstimates, RefuseBeyondTheLimitWithTheEstimate) {
  const ModelParams p = params(PackingParams::Kind::hexagonal, 1.0, 1.0, 1e-6);
  try {
    require_model_fits(estimate_model(p), p, "cfg.toml");
    FAIL() << "a 1 m sample of 1 um disks was accepted";
  } catch (const ResourceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cfg.toml: the model"), std::string::npos) << m;
    EXPECT_NE(m.find("packing.radius = 1e-06"), std::string::npos) << m;
    EXPECT_NE(m.find("memory limit"), std::string::npos) << m;
    EXPECT_GT(e.needed_bytes(), e.limit_bytes());
  }
  // A limit below a small model's estimate refuses it; the default accepts it again.
  const ModelParams small = params(PackingParams::Kind::hexagonal, 0.01, 0.01, 0.5e-3);
  set_memory_limit(1000.0);
  EXPECT_THROW(require_model_fits(estimate_model(small), small, ""), ResourceError);
  set_memory_limit(0.0);
  EXPECT_NO_THROW(require_model_fits(estimate_model(small), small, ""));
}

TEST(ResourceEstimates, ThreadBound) {
  EXPECT_GE(max_threads(), 4);
  EXPECT_LE(max_threads(), kThreadBound);
}

}  // namespace
}  // namespace demdfn
