#pragma once
// Test helper: a recorder written in LCM's handler style, void on(const lcm::ReceiveBuffer*,
// const std::string& channel, const T* msg), subscribed on an app::Bus (which decodes, and hands
// no ReceiveBuffer: the recorders never read it).

#include <lcm/lcm-cpp.hpp>

#include <string>

#include "app/bus.hpp"

namespace forehand::test_support {

template <class T, class H>
void watch(app::Bus& bus, const std::string& channel, void (H::*handler)(const lcm::ReceiveBuffer*, const std::string&, const T*),
           H* recorder) {
  bus.subscribe<T>(channel, [recorder, handler, channel](const T& msg) { (recorder->*handler)(nullptr, channel, &msg); });
}

}  // namespace forehand::test_support
