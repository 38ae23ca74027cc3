#include "tools/launcher/proc.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace forehand::tools {

long long process_start_ticks(pid_t pid) {
  if (pid <= 0) return -1;
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!f || !std::getline(f, text)) return -1;
  // "pid (comm) state ppid ...": comm may hold spaces and parentheses, so fields count from the last ')'.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(text.substr(close + 1));
  std::string field;
  long long start = -1;
  for (int i = 3; i <= 22 && rest >> field; ++i) {
    if (i == 3 && (field == "Z" || field == "X")) return -1;
    if (i == 22) start = std::stoll(field);
  }
  return start;
}

bool process_alive(pid_t pid, long long start_ticks) {
  const long long now = process_start_ticks(pid);
  return now >= 0 && now == start_ticks;
}

long peak_rss_kb(pid_t pid) {
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/status").c_str(), "r");
  if (!f) return -1;
  char line[256];
  long kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %ld kB", &kb) == 1) break;
  std::fclose(f);
  return kb;
}

}  // namespace forehand::tools
