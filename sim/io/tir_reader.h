#pragma once
// Reader for TNO/ADAMS .tir tyre property files (MF 5.2, 6.1 and 6.2).
//
// Format: `[SECTION]` headers, `KEY = value` lines, strings in single quotes,
// `!` or `$` starting a comment anywhere outside a string. Keys lksim does not
// use are ignored, as other tools' files carry many; keys it uses must parse
// as finite numbers. Missing required coefficients, unknown FITTYP values and
// unphysical dimensions are errors (InputError with the line).

#include <string>

#include "tyre/mf_params.h"

namespace lksim {

MfParams ParseTir(const std::string& text, const std::string& file_name);
MfParams LoadTir(const std::string& path);  // ReadSource + ParseTir

}  // namespace lksim
