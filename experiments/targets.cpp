// The list the CLI builds `repro <target>` from: one line per target of SPEC §7.
#include "all.hpp"
#include "fig10_11.hpp"
#include "fig13.hpp"
#include "fig3.hpp"
#include "fig4.hpp"
#include "fig5.hpp"
#include "fig6_9.hpp"
#include "scale.hpp"
#include "study.hpp"
#include "table3.hpp"
#include "target.hpp"

namespace swarmtrack::experiments {

std::vector<Target> targets() {
  return {table3::target(),   fig3::target(),  fig4::target(),  fig5::target(),  fig6_9::target(),
          fig10_11::target(), fig13::target(), scale::target(), study::target(), all::target()};
}

}  // namespace swarmtrack::experiments
