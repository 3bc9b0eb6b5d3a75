#include "source/sessionframes.h"

namespace spectramap {

std::string sessionFrameName(const std::filesystem::path& session, int sessionFrame) {
    return session.string() + " #" + std::to_string(sessionFrame);
}

}  // namespace spectramap
