// "did you mean 'height_m'?" for an unknown key: most mistakes are a missing unit suffix or a typo.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace slopesph::api {

// The known key closest to `unknown`, when one is close enough to be what the user meant: the
// key with its unit suffix ("height" -> "height_m"), or a few letters off ("poison_ratio").
std::optional<std::string> suggest_key(const std::string& unknown,
                                       const std::vector<std::string>& known);

}  // namespace slopesph::api
