// The approximation choice has one name everywhere (CLI --approx, the workstation's list, the session file).
#include <gtest/gtest.h>

#include "segment/approximationchoice.h"

using namespace spectramap;

TEST(ApproximationChoice, EveryChoiceRoundTripsThroughItsName) {
    const std::vector<ApproximationChoice> choices = approximationChoices();
    ASSERT_EQ(choices.size(), 3u);
    std::vector<std::string> names;
    for (const ApproximationChoice& choice : choices) {
        names.push_back(approximationChoiceName(choice));
        EXPECT_EQ(approximationChoiceFromName(names.back()), std::optional<ApproximationChoice>(choice));
    }
    EXPECT_EQ(names, (std::vector<std::string>{"thickness", "dp", "none"}));
}

TEST(ApproximationChoice, NamesAreCaseInsensitiveAndUnknownOnesAreNone) {
    EXPECT_EQ(approximationChoiceFromName("DP"),
              std::optional<ApproximationChoice>(ApproximationMethod::DouglasPeucker));
    const std::optional<ApproximationChoice> none = approximationChoiceFromName("None");
    ASSERT_TRUE(none.has_value());  // a choice, and that choice is no approximation
    EXPECT_FALSE(none->has_value());
    EXPECT_FALSE(approximationChoiceFromName("spline").has_value());
    EXPECT_FALSE(approximationChoiceFromName("").has_value());
}
