#include "evaluate/classmatching.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace spectramap {

namespace {

std::string normalised(const std::string& name) {
    const auto first = name.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    const auto last = name.find_last_not_of(" \t\r\n");
    std::string out = name.substr(first, last - first + 1);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return out;
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
    return out.empty() ? "(none)" : out;
}

std::string className(int value) {
    return "class " + std::to_string(value);
}

template <typename List>
std::vector<std::string> namesOf(const List& list) {
    std::vector<std::string> out;
    for (const auto& c : list) out.push_back(normalised(c.name).empty() ? className(c.value) : c.name);
    return out;
}

template <typename List>
bool named(const List& list) {
    return std::any_of(list.begin(), list.end(), [](const auto& c) { return !normalised(c.name).empty(); });
}

std::vector<EvaluationClass> classifierClasses(const std::vector<EvaluationClass>& predicted) {
    std::vector<EvaluationClass> out;
    for (const EvaluationClass& c : predicted)
        if (c.value != 0) out.push_back(c);
    return out;
}

std::vector<EvaluationClass> libraryClasses(const SpectralLibrary& library) {
    std::vector<EvaluationClass> classes;
    for (const SpectralClass& c : library.classes()) classes.push_back({c.id, c.name});
    return classes;
}

// Truth classes that no classifier class maps to: their pixels are never predicted.
std::vector<std::string> unmatched(const std::vector<EvaluationClass>& classes,
                                   const std::map<int, int>& truthValueOf) {
    std::vector<std::string> out;
    for (const EvaluationClass& t : classes)
        if (std::none_of(truthValueOf.begin(), truthValueOf.end(),
                         [&](const auto& entry) { return entry.second == t.value; }))
            out.push_back(t.name);
    return out;
}

}  // namespace

std::string matchedByText(MatchedBy how) {
    switch (how) {
        case MatchedBy::Name:
            return "by name";
        case MatchedBy::Hand:
            return "by hand";
        case MatchedBy::TruthItself:
            return "the truth's own classes";
        case MatchedBy::Id:
            return "by id (neither side has class names)";
    }
    return {};
}

namespace {

// `presentTruth`: the truth's classes for the message when its categories are not all there is.
ClassMatching matchImpl(const std::vector<EvaluationClass>& predicted,
                        const std::vector<LabelCategory>& truthCategories,
                        const std::vector<EvaluationClass>& presentTruth, int ignoreTruth) {
    std::vector<LabelCategory> truth;
    for (const LabelCategory& c : truthCategories)
        if (c.value != 0 && c.value != ignoreTruth) truth.push_back(c);
    const std::vector<EvaluationClass> classifier = classifierClasses(predicted);
    const std::string sides = "Classifier classes: " + joined(namesOf(classifier)) + "; truth classes: " +
                              joined(presentTruth.empty() ? namesOf(truth) : namesOf(presentTruth));

    ClassMatching m;
    if (!named(truth) && !named(classifier)) {
        // No names anywhere: the ids are all there is (the caller says the classes were matched by id).
        m.matchedBy = MatchedBy::Id;
        for (const EvaluationClass& c : classifier) m.truthValueOf[c.value] = c.value;
        for (const LabelCategory& t : truth) m.classes.push_back({t.value, className(t.value)});
        return m;
    }
    // Taking ids as agreeing here would be a guess that is wrong whenever the two were numbered apart.
    if (!named(truth))
        throw TruthNamesMissing(
            "the truth raster has no class names, so which of its values is which "
            "classifier class cannot be told (the two number their classes apart). " +
            sides);
    if (!named(classifier))
        throw Error(
            "the classifier's classes have no names, so they cannot be matched to the truth "
            "classes by name. " +
            sides);

    std::vector<std::string> missing;
    for (const EvaluationClass& c : classifier) {
        const auto it = std::find_if(truth.begin(), truth.end(),
                                     [&](const auto& t) { return normalised(t.name) == normalised(c.name); });
        if (it == truth.end())
            missing.push_back(c.name);
        else
            m.truthValueOf[c.value] = it->value;
    }
    if (!missing.empty())
        throw Error("cannot match the classes by name: " + joined(missing) +
                    " not among the truth classes. " + sides);
    for (const LabelCategory& t : truth)
        m.classes.push_back({t.value, normalised(t.name).empty() ? className(t.value) : t.name});
    m.unmatchedTruth = unmatched(m.classes, m.truthValueOf);
    return m;
}

}  // namespace

ClassMatching matchClasses(const std::vector<EvaluationClass>& predicted,
                           const std::vector<LabelCategory>& truthCategories, int ignoreTruth) {
    return matchImpl(predicted, truthCategories, {}, ignoreTruth);
}

ClassMatching matchClasses(const SpectralLibrary& library, const LabelRaster& truth, int ignoreTruth) {
    return matchImpl(libraryClasses(library), truth.categories, truthClasses(truth, ignoreTruth),
                     ignoreTruth);
}

ClassMatching matchClasses(const LabelRaster& predicted, const LabelRaster& truth, int ignoreTruth) {
    std::vector<EvaluationClass> classes;
    for (const LabelCategory& c : predicted.categories) classes.push_back({c.value, c.name});
    return matchImpl(classes, truth.categories, truthClasses(truth, ignoreTruth), ignoreTruth);
}

std::vector<EvaluationClass> truthClasses(const LabelRaster& truth, int ignoreTruth) {
    std::set<int> values;
    for (const LabelCategory& c : truth.categories) values.insert(c.value);
    for (std::uint16_t v : truth.labels) values.insert(v);
    std::vector<EvaluationClass> out;
    for (int v : values) {
        if (v == 0 || v == ignoreTruth) continue;
        const LabelCategory* c = truth.category(v);
        out.push_back({v, c && !normalised(c->name).empty() ? c->name : className(v)});
    }
    return out;
}

ClassMatching matchClassesByHand(const std::vector<EvaluationClass>& predicted, const LabelRaster& truth,
                                 const std::map<int, int>& classifierOfTruth, int ignoreTruth) {
    const std::vector<EvaluationClass> classifier = classifierClasses(predicted);
    ClassMatching m;
    m.matchedBy = MatchedBy::Hand;
    m.classes = truthClasses(truth, ignoreTruth);
    const auto nameOf = [&](int id) {
        const auto it =
            std::find_if(classifier.begin(), classifier.end(), [&](const auto& c) { return c.value == id; });
        return it == classifier.end() ? std::string{} : it->name;
    };
    for (const auto& entry : classifierOfTruth) {
        // Plain names, not a structured binding: clang 14 cannot capture bindings in a lambda.
        const int truthValue = entry.first;
        const int classId = entry.second;
        if (std::none_of(m.classes.begin(), m.classes.end(),
                         [&](const auto& t) { return t.value == truthValue; }))
            throw Error("the class mapping names the truth value " + std::to_string(truthValue) +
                        ", which the truth raster does not have");
        if (classId == 0) continue;
        if (std::none_of(classifier.begin(), classifier.end(),
                         [&](const auto& c) { return c.value == classId; }))
            throw Error("the class mapping names the class id " + std::to_string(classId) +
                        ", which the classifier does not have");
        const auto [it, fresh] = m.truthValueOf.emplace(classId, truthValue);
        if (!fresh)
            throw Error("\"" + nameOf(classId) + "\" is chosen for two truth values, " +
                        std::to_string(it->second) + " and " + std::to_string(truthValue) +
                        ": each class can be only one of them");
    }
    std::vector<std::string> left;
    for (const EvaluationClass& c : classifier)
        if (!m.truthValueOf.count(c.value)) left.push_back(c.name);
    if (!left.empty())
        throw Error("choose a truth value for " + joined(left) + " (every classifier class needs one)");
    m.unmatchedTruth = unmatched(m.classes, m.truthValueOf);
    return m;
}

ClassMatching matchClassesByHand(const SpectralLibrary& library, const LabelRaster& truth,
                                 const std::map<int, int>& classifierOfTruth, int ignoreTruth) {
    return matchClassesByHand(libraryClasses(library), truth, classifierOfTruth, ignoreTruth);
}

ClassMatching matchTruthItself(const LabelRaster& truth, int ignoreTruth) {
    ClassMatching m;
    m.matchedBy = MatchedBy::TruthItself;
    m.classes = truthClasses(truth, ignoreTruth);
    for (const EvaluationClass& c : m.classes) m.truthValueOf[c.value] = c.value;
    return m;
}

std::vector<std::uint16_t> toTruthNumbering(const std::vector<std::uint16_t>& predicted,
                                            const ClassMatching& matching) {
    std::vector<std::uint16_t> out(predicted.size(), 0);
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        if (predicted[i] == 0) continue;
        const auto it = matching.truthValueOf.find(predicted[i]);
        if (it != matching.truthValueOf.end())
            out[i] = static_cast<std::uint16_t>(it->second);
        else if (matching.matchedBy == MatchedBy::Id)
            out[i] = predicted[i];  // matched by id: a value without a category keeps its id
        else
            throw Error("predicted label " + std::to_string(predicted[i]) + " has no truth class to match");
    }
    return out;
}

}  // namespace spectramap
