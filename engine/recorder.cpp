// The recorder is header-only for now; this file keeps the layout one-to-one with the tests.
#include "engine/recorder.h"
