#include "widgets/common/core_metatypes.h"

namespace needlesteer::widgets {

void registerCoreMetaTypes() {
    qRegisterMetaType<Configuration>("needlesteer::Configuration");
}

}  // namespace needlesteer::widgets
