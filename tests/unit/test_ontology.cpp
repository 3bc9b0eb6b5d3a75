// The Turtle export parsed back by a small reader of the Turtle subset (prefixes, IRIs, prefixed names, 'a',
// literals with datatype, integers, ';' and ',' lists) and checked triple by triple.
#include <gtest/gtest.h>

#include <ogr_geometry.h>

#include <cctype>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "export/ontologyexport.h"
#include "map/semanticmap.h"

using namespace spectramap;

namespace {

struct Triple {
    std::string s, p, o;  // IRIs in full; literals as "\"text\"" plus "^^<datatype>" when typed
};

class TurtleReader {
  public:
    explicit TurtleReader(const std::string& text) : t_(text) {}

    std::vector<Triple> read() {
        std::vector<Triple> triples;
        while (true) {
            skip();
            if (i_ >= t_.size()) break;
            if (t_.compare(i_, 7, "@prefix") == 0) {
                i_ += 7;
                skip();
                const std::size_t colon = t_.find(':', i_);
                const std::string name = t_.substr(i_, colon - i_);
                i_ = colon + 1;
                skip();
                prefixes_[name] = iri();
                expect('.');
                continue;
            }
            const std::string subject = term();
            while (true) {
                const std::string predicate = term();
                while (true) {
                    triples.push_back({subject, predicate, term()});
                    skip();
                    if (t_[i_] != ',') break;
                    ++i_;
                }
                skip();
                if (t_[i_] == ';') {
                    ++i_;
                    continue;
                }
                expect('.');
                break;
            }
        }
        return triples;
    }

  private:
    void skip() {
        while (i_ < t_.size() && (std::isspace(static_cast<unsigned char>(t_[i_])) || t_[i_] == '#'))
            if (t_[i_] == '#')
                i_ = t_.find('\n', i_) == std::string::npos ? t_.size() : t_.find('\n', i_);
            else
                ++i_;
    }
    void expect(char c) {
        skip();
        if (i_ >= t_.size() || t_[i_] != c)
            throw std::runtime_error(std::string("expected ") + c + " at " + std::to_string(i_));
        ++i_;
    }
    std::string iri() {
        const std::size_t end = t_.find('>', i_);
        std::string out = t_.substr(i_ + 1, end - i_ - 1);
        i_ = end + 1;
        return out;
    }
    std::string term() {
        skip();
        if (t_[i_] == '<') return iri();
        if (t_[i_] == '"') {
            std::string text = "\"";
            for (++i_; t_[i_] != '"'; ++i_) {
                if (t_[i_] == '\\') ++i_;
                text += t_[i_];
            }
            ++i_;
            text += '"';
            if (t_.compare(i_, 2, "^^") == 0) {
                i_ += 2;
                text += "^^" + term();
            }
            return text;
        }
        std::size_t end = i_;
        while (end < t_.size() && !std::isspace(static_cast<unsigned char>(t_[end])) && t_[end] != ';' &&
               t_[end] != ',' &&
               !(t_[end] == '.' &&
                 (end + 1 >= t_.size() || std::isspace(static_cast<unsigned char>(t_[end + 1])))))
            ++end;
        const std::string word = t_.substr(i_, end - i_);
        i_ = end;
        if (word == "a") return "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
        const std::size_t colon = word.find(':');
        if (colon == std::string::npos) return word;  // a number
        auto it = prefixes_.find(word.substr(0, colon));
        if (it == prefixes_.end()) throw std::runtime_error("unknown prefix in " + word);
        return it->second + word.substr(colon + 1);
    }

    const std::string& t_;
    std::size_t i_ = 0;
    std::map<std::string, std::string> prefixes_;
};

OGRPolygon rect(double x0, double y0, double x1, double y1) {
    OGRPolygon p;
    auto* r = new OGRLinearRing();
    for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}}) r->addPoint(x, y);
    p.addRingDirectly(r);
    return p;
}

bool has(const std::vector<Triple>& triples, const std::string& s, const std::string& p,
         const std::string& o) {
    for (const Triple& t : triples)
        if (t.s == s && t.p == p && t.o == o) return true;
    return false;
}

const std::string kSm = kSpectramapOntologyIri;
const std::string kType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
const std::string kSubClass = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
const std::string kGeo = "http://www.opengis.net/ont/geosparql#";

}  // namespace

TEST(ExportTurtle, FeaturesLabelsAndShapesParseBack) {
    SemanticMap map(UtmZone{56, false}, {{1, "grass", "landscape/vegetation/grass", {0, 160, 0}},
                                         {2, "pond \"A\"", "", {0, 0, 255}}});
    MapFootprint f;
    f.frameId = 7;
    f.centre = {300010, 6250010};
    f.outline = {{300000, 6250020}, {300020, 6250020}, {300020, 6250000}, {300000, 6250000}};
    map.addFrame(
        f, {{1, rect(300000, 6250000, 300010, 6250020), 0.25}, {2, rect(300010, 6250000, 300020, 6250020)}});
    const std::string ttl = mapToTurtle(map);
    const std::vector<Triple> triples = TurtleReader(ttl).read();

    EXPECT_TRUE(has(triples, kSm + "Feature", kSubClass, kSm + "Thing"));
    EXPECT_TRUE(has(triples, kSm + "label_landscape_vegetation_grass", kSubClass,
                    kSm + "label_landscape_vegetation"));
    EXPECT_TRUE(has(triples, kSm + "label_landscape", kSubClass, kSm + "InstanceLabel"));
    int features = 0;
    for (const Triple& t : triples) features += t.p == kType && t.o == kSm + "Feature";
    EXPECT_EQ(features, 2);
    // The grass feature: its label class, area, frame and geometry.
    std::string grass;
    for (const Triple& t : triples)
        if (t.p == kSm + "className" && t.o == "\"grass\"") grass = t.s;
    ASSERT_FALSE(grass.empty());
    EXPECT_TRUE(has(triples, grass, kType, kSm + "label_landscape_vegetation_grass"));
    EXPECT_TRUE(has(triples, grass, kSm + "areaM2", "\"200\"^^http://www.w3.org/2001/XMLSchema#double"));
    EXPECT_TRUE(has(triples, grass, kSm + "frame", "7"));
    EXPECT_TRUE(has(triples, grass, kSm + "meanScore", "\"0.25\"^^http://www.w3.org/2001/XMLSchema#double"));
    std::string shape, wkt;
    for (const Triple& t : triples)
        if (t.s == grass && t.p == kGeo + "hasGeometry") shape = t.o;
    for (const Triple& t : triples)
        if (t.s == shape && t.p == kGeo + "asWKT") wkt = t.o;
    const std::string crs = "<http://www.opengis.net/def/crs/EPSG/0/32756> ";
    ASSERT_EQ(wkt.rfind("\"" + crs, 0), 0u) << wkt;
    const std::size_t end = wkt.find("\"^^" + kGeo + "wktLiteral");
    ASSERT_NE(end, std::string::npos);
    OGRGeometry* g = nullptr;
    const std::string body = wkt.substr(1 + crs.size(), end - 1 - crs.size());
    ASSERT_EQ(OGRGeometryFactory::createFromWkt(body.c_str(), nullptr, &g), OGRERR_NONE) << body;
    EXPECT_TRUE(g->IsValid());
    EXPECT_NEAR(g->toMultiPolygon()->get_Area(), 200, 1e-9);
    OGRGeometryFactory::destroyGeometry(g);
    // A quote in a class name survives; a class without a label path gets "things/<name>".
    EXPECT_NE(ttl.find("sm:className \"pond \\\"A\\\"\""), std::string::npos);
    EXPECT_EQ(labelClassName("things/pond \"A\""), "label_things_pond%20%22A%22");
}

// Labels that differ only in punctuation, or in where a segment ends, name different classes.
TEST(ExportTurtle, LabelClassNamesAreDistinctAndStable) {
    const std::vector<std::string> labels{"a/x y", "a/x_y", "a/x-y", "a/x/y", "a_x/y", "a/x%20y", "a/xy"};
    std::set<std::string> names;
    for (const std::string& label : labels) names.insert(labelClassName(label));
    EXPECT_EQ(names.size(), labels.size());
    EXPECT_EQ(labelClassName("a/x y"), "label_a_x%20y");
    EXPECT_EQ(labelClassName("a/x_y"), "label_a_x%5Fy");
    EXPECT_EQ(labelClassName("objects/caf\xc3\xa9"), "label_objects_caf%C3%A9");
    // The names parse back as prefixed names of one class each in the written Turtle.
    SemanticMap map(UtmZone{56, false}, {{1, "space", "a/x y", {1, 2, 3}}, {2, "under", "a/x_y", {4, 5, 6}}});
    MapFootprint f;
    f.frameId = 1;
    f.centre = {300010, 6250010};
    f.outline = {{300000, 6250020}, {300020, 6250020}, {300020, 6250000}, {300000, 6250000}};
    map.addFrame(f,
                 {{1, rect(300000, 6250000, 300010, 6250020)}, {2, rect(300010, 6250000, 300020, 6250020)}});
    const std::vector<Triple> triples = TurtleReader(mapToTurtle(map)).read();
    EXPECT_TRUE(has(triples, kSm + "label_a_x%20y", kSubClass, kSm + "label_a"));
    EXPECT_TRUE(has(triples, kSm + "label_a_x%5Fy", kSubClass, kSm + "label_a"));
    EXPECT_TRUE(has(triples, kSm + "feature_1", kType, kSm + "label_a_x%20y"));
    EXPECT_TRUE(has(triples, kSm + "feature_2", kType, kSm + "label_a_x%5Fy"));
}
