#pragma once
// Shared helpers for the lksim tests.
#include <string>

#include "io/tir_reader.h"
#include "tyre/mf_params.h"

namespace lksim::test {

inline MfParams ShippedTyre() {
  return LoadTir(LKSIM_SOURCE_DIR "/assets/tyres/pacejka2006_205_60R15.tir");
}

// Runs a shell command, returns its exit status and fills `output` with its
// stdout and stderr.
int RunCommand(const std::string& cmd, std::string* output = nullptr);

// The lksim binary under test.
inline std::string Lksim() { return LKSIM_BINARY; }

std::string ReadFile(const std::string& path);
std::string TempDir();  // a fresh folder for this test

}  // namespace lksim::test
