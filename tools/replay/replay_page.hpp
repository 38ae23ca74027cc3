#pragma once

namespace forehand::replay {

/// tools/replay/replay_page.html, built into the binary (see embed_page.cmake). The data goes
/// where the template says __REPLAY_DATA__.
extern const char* const kReplayPage;

}  // namespace forehand::replay
