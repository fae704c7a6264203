// SPDX-License-Identifier: GPL-3.0-or-later
// The 3D view's compiled-in resources (resources/view3d.qrc) live in a static library, whose
// initialiser a linker may drop: this registers them explicitly, once.
#pragma once

namespace ofs::ide::view3d {

void registerResources();

} // namespace ofs::ide::view3d
