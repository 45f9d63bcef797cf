#include "solver/observer.h"

namespace slopesph {

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::gravity:
      return "gravity";
    case Stage::shaking:
      return "shaking";
    case Stage::writing:
      return "writing";
    case Stage::done:
      return "done";
  }
  return "unknown";
}

}  // namespace slopesph
