// A runtime source that breaks the module rules (module_rules_catches_an_include).
#include "sinew/import/asset.hpp"
