// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/view3d/resource_init.h"

#include <QtGlobal>

// Q_INIT_RESOURCE must be used outside any namespace.
static void initView3dResources() {
    Q_INIT_RESOURCE(view3d);
}

namespace ofs::ide::view3d {

void registerResources() {
    static const bool done = (initView3dResources(), true);
    (void)done;
}

} // namespace ofs::ide::view3d
