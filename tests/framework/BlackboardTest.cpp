#include <gtest/gtest.h>

#include <sstream>

#include "TestRepresentations.h"
#include "fovea/Blackboard.h"

TEST(Blackboard, SameTypeUnderSeveralNames) {
  fovea::Blackboard b;
  b.add<Number>("VisionLayer").value = 1;
  b.add<Number>("StaticLayer").value = 2;
  EXPECT_EQ(b.get<Number>("VisionLayer").value, 1);
  EXPECT_EQ(b.get<Number>("StaticLayer").value, 2);
  EXPECT_EQ(b.names(), (std::vector<std::string>{"StaticLayer", "VisionLayer"}));
}

TEST(Blackboard, AddingAgainKeepsTheValue) {
  fovea::Blackboard b;
  b.add<Number>("Raw").value = 3;
  EXPECT_EQ(b.add<Number>("Raw").value, 3);
}

TEST(Blackboard, TypeIsChecked) {
  fovea::Blackboard b;
  b.add<Number>("Raw");
  try {
    b.get<Text>("Raw");
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "representation 'Raw' is a 'Number', not a 'Text'");
  }
  try {
    b.add<Text>("Raw");
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "representation 'Raw' already exists as 'Number', not 'Text'");
  }
  EXPECT_THROW(b.get<Number>("Missing"), std::out_of_range);
}

TEST(Blackboard, EntriesSerialiseThroughTheirTypeOperations) {
  fovea::Blackboard b;
  b.add<Number>("Raw").value = 2.5;
  const auto* entry = b.find("Raw");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->type->name, "Number");
  EXPECT_EQ(entry->type->version, 1);

  std::stringstream binary;
  entry->type->saveBinary(entry->data.get(), binary);
  Number copy;
  entry->type->loadBinary(&copy, binary);
  EXPECT_EQ(copy.value, 2.5);

  std::stringstream json;
  entry->type->saveJson(entry->data.get(), json);
  EXPECT_NE(json.str().find("\"value\": 2.5"), std::string::npos) << json.str();
}
