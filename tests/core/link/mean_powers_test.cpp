// LinkModel::mean_powers_mW, the per-cell power the radio map's border squares associate
// with, equals compute_powers()' mean_mW: above 100 m (every link LoS) and below, where the
// LoS probability mixes the two path losses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "skylink/link/link_model.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

TEST(MeanPowersTest, EqualsComputePowersForEveryCell) {
  const Scenario s;
  const LinkModel model(s, make_hex_layout(s.network, s.antenna));
  LinkWorkspace ws = model.make_workspace();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-3000.0, 3000.0);
  std::vector<std::int32_t> cells(model.cell_count());
  for (std::size_t k = 0; k < cells.size(); ++k) cells[k] = static_cast<std::int32_t>(k);
  std::vector<double> out(cells.size());
  for (double height_m : {30.0, 60.0, 150.0, 300.0}) {
    for (int n = 0; n < 50; ++n) {
      const Position3 p{xy(rng), xy(rng), height_m};
      model.compute_powers(p, ws);
      model.mean_powers_mW(p, cells.data(), cells.size(), out.data());
      for (std::size_t k = 0; k < cells.size(); ++k) {
        EXPECT_NEAR(out[k], ws.powers.mean_mW[static_cast<Eigen::Index>(k)],
                    1e-12 * ws.powers.mean_mW[static_cast<Eigen::Index>(k)])
            << "h=" << height_m << " cell " << k;
      }
    }
  }
}

}  // namespace
}  // namespace skylink
