#pragma once
// Checkpoint files of a run: DIR/checkpoint/state.bin, the previous one kept as
// state.prev.bin. A file is written to a temporary name and renamed, so that a run killed
// while writing leaves the last complete checkpoint in place.
// Layout: "HYWAVECK", u32 format version, u64 case hash (io::Case::physics_hash), u64 payload
// size, u64 FNV-1a checksum of the payload, then the payload (an Archive's bytes).
#include <cstdint>
#include <functional>
#include <string>

namespace hywave {

inline constexpr std::uint32_t kCheckpointVersion = 4;

// Under MPI each rank writes its own file: rank 0 state.bin, rank r state.rank<r>.bin (and
// their .prev.bin); `before_commit` (a barrier) runs between the temporary file and the
// rename, so that the ranks' files change together.
std::string checkpoint_path(const std::string& dir, int rank = 0);  // DIR/checkpoint/state.bin
void write_checkpoint(const std::string& dir, std::uint64_t case_hash, const std::string& payload, int rank = 0,
                      const std::function<void()>& before_commit = {});
// The payload of DIR's checkpoint. Throws InputError (exit 2), naming the file, when there
// is none, when it is truncated or corrupted, or when it was written for another case.
std::string read_checkpoint(const std::string& dir, std::uint64_t case_hash, int rank = 0);

}  // namespace hywave
