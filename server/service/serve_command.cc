// Placeholder until this command is implemented; it says so instead of pretending to work.
#include <cstdio>

#include "server/commands.h"

namespace slopesph::cli {

int serve_command(const Arguments& /*args*/) {
  std::fputs("slopesph: this command is not implemented yet\n", stderr);
  return 2;
}

}  // namespace slopesph::cli
