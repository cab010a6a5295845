#pragma once
// Progress of a long command on stderr: a bar on a terminal, a line every
// 10 % otherwise (logs, CI). Safe to call from one thread at a time.
#include <string>

namespace lksim {

class Progress {
 public:
  // `command` names the command in the lines ("render"), `units` what is
  // counted ("frames").
  Progress(std::string command, std::string units, long total);
  void Update(long done);

 private:
  std::string command_, units_;
  long total_;
  bool tty_;
  int last_ = -1;
};

}  // namespace lksim
