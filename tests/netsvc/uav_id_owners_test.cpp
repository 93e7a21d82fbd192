// The operator's uav_id allocation (service.uav_id_owners): validation names the entry and
// what is wrong with it; owner_of finds the one identity of an id, or none.
#include "skylink/netsvc/uav_id_owners.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace skylink::netsvc {
namespace {

TEST(UavIdOwners, EachIdHasItsOneIdentityOrNone) {
  const UavIdOwners owners({{"fleet-b", "5001-10000,20000"}, {"fleet-a", "1-5000"}});
  EXPECT_FALSE(owners.empty());
  EXPECT_EQ(owners.owner_of(1), "fleet-a");
  EXPECT_EQ(owners.owner_of(5000), "fleet-a");
  EXPECT_EQ(owners.owner_of(5001), "fleet-b");
  EXPECT_EQ(owners.owner_of(10000), "fleet-b");
  EXPECT_EQ(owners.owner_of(20000), "fleet-b");
  EXPECT_EQ(owners.owner_of(0), std::nullopt);
  EXPECT_EQ(owners.owner_of(10001), std::nullopt);
  EXPECT_EQ(owners.owner_of(4'294'967'295U), std::nullopt);
  EXPECT_TRUE(UavIdOwners().empty());
}

TEST(UavIdOwners, ValidationNamesTheEntry) {
  EXPECT_TRUE(validate_uav_id_owners({}).empty());
  EXPECT_TRUE(validate_uav_id_owners({{"a", "1-10"}, {"b", "11"}}).empty());

  FieldErrors errors = validate_uav_id_owners({{"a", "1-10"}, {"b", "10-20"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "service.uav_id_owners.b");
  EXPECT_EQ(errors[0].value, "10-20");
  EXPECT_EQ(errors[0].allowed, "ids no other identity holds (10-20 overlaps 1-10 of 'a')");

  errors = validate_uav_id_owners({{"a", "9-2"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "service.uav_id_owners.a");
  EXPECT_EQ(errors[0].value, "9-2");

  errors = validate_uav_id_owners({{"", "1"}, {std::string(256, 'x'), "2"}});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].field, "service.uav_id_owners");
  EXPECT_NE(errors[0].allowed.find("1 to 255 characters"), std::string::npos);

  // The same identity twice over one id is an overlap too.
  EXPECT_EQ(validate_uav_id_owners({{"a", "1-5,3"}}).size(), 1u);
  EXPECT_THROW(UavIdOwners({{"a", "1-10"}, {"b", "5"}}), std::invalid_argument);
}

}  // namespace
}  // namespace skylink::netsvc
