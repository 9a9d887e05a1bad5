// The motion-matching tests' shared data: the two O3DE clips in assets/O3DEMotionMatching (the
// run's pivot turn, then the walk's added by add_clips_from) and their database built with
// examples/motion-matching-schema.json, built once per test binary.
#pragma once

#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "sinew/import/asset.hpp"
#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"
#include "sinew/runtime/motion_database.hpp"

namespace sinew::test {

inline const std::string kDir = std::string(SINEW_ASSETS_DIR) + "/O3DEMotionMatching/";
inline const std::string kSchemaFile = std::string(SINEW_SOURCE_DIR) + "/examples/motion-matching-schema.json";

struct O3de {
  Asset asset;
  MotionDatabase db;
};

inline const O3de& o3de() {
  static const O3de data = [] {
    O3de d;
    Result<Asset> a = import_asset(kDir + "RunPivotTurn1.fbx");
    EXPECT_TRUE(a.ok()) << a.error().message;
    Result<Asset> b = import_asset(kDir + "WalkPivotTurn1.fbx");
    EXPECT_TRUE(b.ok()) << b.error().message;
    d.asset = std::move(a).value();
    EXPECT_FALSE(add_clips_from(d.asset, *b).has_value());
    Result<MotionSchema> schema = load_motion_schema(kSchemaFile);
    EXPECT_TRUE(schema.ok()) << schema.error().message;
    Result<MotionDatabase> db = build_motion_database(*schema, d.asset.skeleton, d.asset.clips);
    EXPECT_TRUE(db.ok()) << db.error().message;
    d.db = std::move(db).value();
    return d;
  }();
  return data;
}

}  // namespace sinew::test
