#pragma once
// Progress on long runs: a bar on a terminal, plain lines at each tenth otherwise.

#include <string>

namespace footfall::cli {

class Progress {
 public:
  Progress(std::string label, int total, bool quiet);
  void update(int done);
  void finish();

 private:
  std::string label_;
  int total_;
  bool quiet_;
  bool tty_;
  int last_tenth_{-1};
  bool finished_{false};
};

}  // namespace footfall::cli
