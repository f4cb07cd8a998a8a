#include "core/incidence.hpp"

namespace demdfn {

void Incidence::build(std::size_t particle_count, std::span<const std::int32_t> i,
                      std::span<const std::int32_t> j) {
  offsets.assign(particle_count + 1, 0);
  const std::size_t m = i.size();
  for (std::size_t k = 0; k < m; ++k) {
    ++offsets[i[k] + 1];
    if (j[k] >= 0) ++offsets[j[k] + 1];
  }
  for (std::size_t p = 0; p < particle_count; ++p) offsets[p + 1] += offsets[p];
  entries.assign(offsets[particle_count], 0);
  std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
  // Visiting interactions in increasing k keeps every particle's entries sorted by k.
  for (std::size_t k = 0; k < m; ++k) {
    entries[cursor[i[k]]++] = static_cast<std::uint32_t>(2 * k);
    if (j[k] >= 0) entries[cursor[j[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
  }
}

}  // namespace demdfn
