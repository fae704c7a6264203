// SPDX-License-Identifier: GPL-3.0-or-later
// The listing writer: a Program printed as address, bytes and source, one statement a row.
#pragma once

#include "vm/program.h"

#include <string>

namespace ofs::vm {

// Address, bytes and source, one statement a line; an included file's lines follow its
// include, and then every row names its file and line.
std::string listing(const Program& program);

} // namespace ofs::vm
