// same_texture (14) and same_profile (15): every object that shares one attribute with a base,
// whatever else it looks like, into the base; one template, same_attribute.py, whose
// <<attribute>> slot says which (VIMA's same_shape means the outline's family, square or round).
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm {

std::string AttributeSlot(Family family) {
  if (family == Family::kSameTexture) return "'texture'";
  if (family == Family::kSameProfile) return "'profile'";
  return "";
}

namespace internal {
namespace {

std::vector<Example> TextureExamples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kSameTexture,
           Naming::kQuery,
           "Put all objects with the same texture as {base_obj} into it.",
           0,
           {{"base_obj", TemplateRef("base_obj")},
            {"attribute", AttributeSlot(Family::kSameTexture)}}}};
}

std::vector<Example> ProfileExamples(const std::string& modality) {
  if (modality == "pointing") return {};
  bool text = modality == "text";
  return {{Family::kSameProfile,
           Naming::kQuery,
           text ? "Put all objects with the same profile as the yellow pan into it."
                : "Put all objects with the same profile as {base_obj} into it.",
           0,
           {{"base_obj", text ? "'the yellow pan'" : TemplateRef("base_obj")},
            {"attribute", AttributeSlot(Family::kSameProfile)}}}};
}

// "Put all objects with the same texture as {base_obj} into it.": the object after "as" is the
// base the others go into
Reading ReadSameAttribute(const Tokens& t, size_t verb, size_t same, Family family) {
  size_t as = same;
  while (as < t.size() && !t[as].Is("as")) ++as;
  size_t end = SentenceEnd(t, verb);
  if (as >= end) CannotRead("it does not say which object the others must match (as ...)");
  std::optional<size_t> prep = PutPreposition(t, as + 1, end);
  Reading r;
  r.family = family;
  r.objects["base_obj"] = ObjectReader(t, 0).Read(as + 1, prep.value_or(end), "base_obj");
  return r;
}

// "same texture" said after the put verb
bool ClaimsTexture(const Cues& c) {
  return c.put && c.same && *c.put < c.same->first && c.same->second == Family::kSameTexture;
}

bool ClaimsProfile(const Cues& c) {
  return c.put && c.same && *c.put < c.same->first && c.same->second == Family::kSameProfile;
}

Reading Read(const Cues& c) {
  return ReadSameAttribute(c.t, *c.put, c.same->first, c.same->second);
}

}  // namespace

std::optional<std::pair<size_t, Family>> SameAttribute(const Tokens& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!t[i].Is("same")) continue;
    for (size_t k = i + 1; k < t.size() && k <= i + 2; ++k) {
      if (IsWordOf(t[k], lexicon::kTextureAttribute)) return std::pair{i, Family::kSameTexture};
      if (IsWordOf(t[k], lexicon::kProfileAttribute)) return std::pair{i, Family::kSameProfile};
    }
  }
  return std::nullopt;
}

// ---- the same-attribute frame: "all objects shaped like {base_obj}", "everything that shares
// {base_obj}'s texture" (a quantifier or a plural, an attribute, and the object the others
// match), said again as same_texture's or same_profile's sentence ----

namespace {

constexpr const char* kQuantifiers[] = {"all",      "every",    "each",      "everything", "any",
                                        "anything", "whatever", "whichever", "both"};
constexpr const char* kTextureWords[] = {"texture", "textures", "textured",  "colour",
                                         "colours", "color",    "colors",    "coloured",
                                         "colored", "pattern",  "patterned", "patterns"};
constexpr const char* kProfileWords[] = {"profile", "outline", "silhouette", "shape",
                                         "shaped",  "form",    "shapes",     "outlines"};

// "texture" or "profile" when the instruction names one of them, not both
const char* AttributeName(const Tokens& t) {
  bool texture = FindWordAt(t, kTextureWords, 0, t.size()) != std::string::npos;
  bool profile = FindWordAt(t, kProfileWords, 0, t.size()) != std::string::npos;
  if (texture == profile) return nullptr;
  return texture ? "texture" : "profile";
}

// many objects: a quantifier, or a plural ("the objects of {base_obj}'s shape")
bool FrameAsks(const frames::Reader& r) {
  static const char* const kPlurals[] = {"objects", "ones", "things", "items", "them"};
  const Tokens& t = r.tokens();
  return AttributeName(t) && (FindWordAt(t, kQuantifiers, 0, t.size()) != std::string::npos ||
                              FindWordAt(t, kPlurals, 0, t.size()) != std::string::npos);
}

// the base: the first object or target said by an image or by words
std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  const char* attribute = AttributeName(r.tokens());
  frames::Phrase base;
  for (const frames::Clause& c : r.clauses()) {
    for (const frames::Phrase& p : {c.object, c.target}) {
      if (base.empty() &&
          (p.kind == frames::Phrase::Kind::kImage || p.kind == frames::Phrase::Kind::kWords)) {
        base = p;
      }
    }
  }
  if (base.empty()) {
    out.question = std::string("which object's ") + attribute + " should the others match?";
    return "";
  }
  std::string said = frames::Text(r.tokens(), base);
  out.reading = std::string("same ") + attribute + ": base " + said;
  return std::string("put all objects with the same ") + attribute + " as " + said + " into it.";
}

// the words it knows besides its families' readings
constexpr frames::Words kAttributeWords[] = {kQuantifiers, kTextureWords, kProfileWords};
// one part for both families
constexpr frames::Part kFramePart = {{}, kAttributeWords, 40, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& SameTextureFamily() {
  static const FamilySpec spec = {Family::kSameTexture,
                                  "same_texture",
                                  "same_texture",
                                  "same_attribute.py",
                                  nullptr,
                                  &TextureExamples,
                                  "same texture",
                                  3,
                                  &ClaimsTexture,
                                  &Read,
                                  &kFramePart};
  return spec;
}

const FamilySpec& SameProfileFamily() {
  static const FamilySpec spec = {Family::kSameProfile,
                                  "same_profile",
                                  "same_shape",
                                  "same_attribute.py",
                                  nullptr,
                                  &ProfileExamples,
                                  "same profile",
                                  3,
                                  &ClaimsProfile,
                                  &Read,
                                  &kFramePart};
  return spec;
}

}  // namespace internal
}  // namespace i2a::llm
