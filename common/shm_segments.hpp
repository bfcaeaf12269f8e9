#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace swiftlet {

/// Removes the Fast DDS data-sharing segments (`fast_datasharing_<GUID prefix>_<entity id>` in
/// dir) of a participant whose process ended without removing them itself: killed or crashed.
/// They are files in a tmpfs, that is memory, and the writer pool of a lockstep clock topic is
/// about 100 MB. A Fast DDS 2.x GUID prefix holds the eProsima vendor id (bytes 0-1), the low 16
/// bits of the process id (bytes 4-5) and the participant id (bytes 8-11), so the segments are
/// found by the pid and the participant id the process had. Returns how many were removed.
std::size_t remove_data_sharing_segments(pid_t pid, int participant_id, const std::string& dir = "/dev/shm");

}  // namespace swiftlet
