#include <gtest/gtest.h>

#include "store/storeconnection.h"
#include "util/error.h"

namespace spectramap {
namespace {

TEST(StoreConnection, PasswordsAreRedactedInEveryForm) {
    EXPECT_EQ(redactPassword("PG:dbname=m password=hunter2 host=h"), "PG:dbname=m password=*** host=h");
    EXPECT_EQ(redactPassword("PG:password = 'a b\\' c' host=h"), "PG:password = *** host=h");
    EXPECT_EQ(redactPassword("PG:PASSWORD=x"), "PG:PASSWORD=***");
    EXPECT_EQ(redactPassword("postgresql://u:hunter2@db/m"), "postgresql://u:***@db/m");
    EXPECT_EQ(redactPassword("postgres://db/m?user=u&password=hunter2&x=1"),
              "postgres://db/m?user=u&password=***&x=1");
    EXPECT_EQ(redactPassword("PG:service=team"), "PG:service=team");
    EXPECT_EQ(redactPassword("team.gpkg"), "team.gpkg");
}

TEST(StoreConnection, KindAndFlightIds) {
    EXPECT_EQ(storeKindOf("PG:service=x"), StoreKind::PostGis);
    EXPECT_EQ(storeKindOf("team.gpkg"), StoreKind::GeoPackage);
    EXPECT_NO_THROW(checkFlightId("2024-04-18_field.3"));
    EXPECT_THROW(checkFlightId("a'; DROP TABLE flights; --"), Error);
    EXPECT_THROW(checkFlightId(""), Error);
    EXPECT_THROW(checkFlightId(std::string(65, 'a')), Error);
}

}  // namespace
}  // namespace spectramap
