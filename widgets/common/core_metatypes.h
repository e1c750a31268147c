#pragma once

#include <QMetaType>

#include "core/geometry/configuration.h"

// Core value types that travel in Qt signals (queued across threads or watched by
// QSignalSpy). core/ has no Qt, so the declarations live here.
#include <optional>

Q_DECLARE_METATYPE(needlesteer::Configuration)
Q_DECLARE_METATYPE(std::optional<needlesteer::Configuration>)

namespace needlesteer::widgets {

// Registers the types above with Qt's meta-type system; idempotent.
void registerCoreMetaTypes();

}  // namespace needlesteer::widgets
