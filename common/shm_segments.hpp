#pragma once
// Clean-up and space checks of Fast DDS's data-sharing files in /dev/shm. Files only: it opens no
// DDS participant, and removes only the segments of the participant it is given.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace swiftlet {

/// Removes the Fast DDS data-sharing segments (`fast_datasharing_<GUID prefix>_<entity id>` in
/// dir) of a participant whose process ended without removing them itself: killed or crashed.
/// They are files in a tmpfs, that is memory, and the writer pool of a lockstep clock topic is
/// about 100 MB. A Fast DDS 2.x GUID prefix holds the eProsima vendor id (bytes 0-1), the low 16
/// bits of the process id (bytes 4-5) and the participant id (bytes 8-11), so the segments are
/// found by the pid and the participant id the process had. Returns how many were removed.
std::size_t remove_data_sharing_segments(pid_t pid, int participant_id, const std::string& dir = "/dev/shm");

/// What a launch of separate processes holds in /dev/shm at its peak: a lockstep rectangle with
/// the recorder and a hot standby measured 596 MB (its clock pools and every data-sharing
/// writer's pool), 64 MB and 256 MB mounts ended it by SIGBUS, and 512 MB by SIGBUS in the
/// estimator. Rounded up for margin.
inline constexpr std::uint64_t kLaunchShmBytes = std::uint64_t{768} << 20;

/// Empty when dir (a tmpfs) has need_bytes free; otherwise a message saying how much it has, how
/// much a launch needs and how to grow it. Fast DDS maps its segments there and the first write
/// past the mount's size ends the process with SIGBUS, which no one would read as "disk full".
std::string shm_space_error(std::uint64_t need_bytes = kLaunchShmBytes, const std::string& dir = "/dev/shm");

}  // namespace swiftlet
