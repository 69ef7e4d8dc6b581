// The contact laws a scene can name come from one table (kContactLaws): the
// schema's choices, the parse's name-to-kind and the material check read it,
// so a law named in a scene is the law that runs, and a name the table does
// not know is refused rather than run as another law.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "laws/contact_law.hpp"
#include "scene/scene.hpp"

using namespace triax;

namespace {
const KeySpec& law_key() {
  for (const KeySpec& k : scene_schema())
    if (k.path == "material.contact_law") return k;
  throw std::runtime_error("no material.contact_law in the schema");
}
}  // namespace

TEST(ContactLawTable, EverySchemaChoiceRunsTheLawOfItsName) {
  ASSERT_EQ(law_key().choices.size(), kContactLaws.size());
  for (const std::string& name : law_key().choices) {
    const TriaxialScene s = parse_scene("material: {contact_law: " + name + "}", "law.yaml");
    EXPECT_EQ(contact_law_info(s.material.contact_law).name, name);
    // The law made for that material has the same name (its type's kName).
    const AnyContactLaw law = make_contact_law(s.material, 0.5);
    EXPECT_EQ(std::visit([](const auto& l) { return std::string(l.kName); }, law), name);
  }
}

TEST(ContactLawTable, ANameNotInTheTableIsRefusedNotRunAsTheLinearLaw) {
  EXPECT_FALSE(choice_kind<ContactLawKind>("hooke").has_value());
  try {
    parse_scene("material: {contact_law: hooke}", "law.yaml");
    FAIL() << "an unknown law was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("material.contact_law"), std::string::npos) << e.what();
  }
}

TEST(ContactLawTable, TheMaterialCheckFollowsTheLawsCapabilities) {
  for (const ContactLawInfo& l : kContactLaws) {
    GrainMaterial m;
    m.contact_law = l.kind;
    m.rolling_stiffness_coefficient = 0.5;
    m.rolling_limit_coefficient = 0.5;
    EXPECT_EQ(static_cast<bool>(material_problem(m)), !l.carries_moment) << l.name;
    m.rolling_stiffness_coefficient = 0;
    m.rolling_limit_coefficient = 0;
    EXPECT_FALSE(material_problem(m)) << l.name;
  }
}
