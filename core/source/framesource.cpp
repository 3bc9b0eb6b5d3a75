#include "source/framesource.h"

#include "util/error.h"

namespace spectramap {

void FrameSource::seek(int index) {
    throw Error("cannot seek to frame " + std::to_string(index) + ": " + description() + " is not seekable");
}

const char* nextStatusName(NextStatus status) {
    switch (status) {
        case NextStatus::Frame:
            return "frame";
        case NextStatus::Timeout:
            return "timeout";
        case NextStatus::End:
            return "end";
    }
    return "?";
}

}  // namespace spectramap
