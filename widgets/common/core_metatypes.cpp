#include "widgets/common/core_metatypes.h"

namespace needlesteer::widgets {

void registerCoreMetaTypes() {
    qRegisterMetaType<Configuration>("needlesteer::Configuration");
    qRegisterMetaType<std::optional<Configuration>>("std::optional<needlesteer::Configuration>");
}

}  // namespace needlesteer::widgets
