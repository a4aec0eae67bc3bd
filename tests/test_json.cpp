/// The JSON writer of OUTDIR/summary.json.
#include <gtest/gtest.h>

#include <cmath>

#include "mrmps/io/json.hpp"

using namespace mrmps;

TEST(Json, StringsAreEscaped) {
  EXPECT_EQ(json_string("a\"b\\c\nd"), "\"a\\\"b\\\\c\\u000ad\"");
}

TEST(Json, NestedObjectsNumbersAndNull) {
  JsonObject inner;
  inner.add("n", 3).add("x", 0.5);
  JsonObject j;
  j.add("s", "v").add("ok", true).add("inner", inner).add("nan", std::nan("")).add("list", std::vector<double>{1, 2.5});
  EXPECT_EQ(j.str(),
            "{\n  \"s\": \"v\",\n  \"ok\": true,\n  \"inner\": {\n    \"n\": 3,\n    \"x\": 0.5\n  },\n"
            "  \"nan\": null,\n  \"list\": [1, 2.5]\n}");
}
