#include "recorder/topic_selection.hpp"

#include "core/input_error.hpp"

namespace curvetrack::recorder {

void TopicSelection::add_keys(config::Schema& s, const std::string& verb)
{
  s.add_string_list("namespaces", {}, verb + " only topics under these namespaces ('/' = root-level topics); [] = all");
  s.add_string_list("allow", {}, verb + " only topics matching one of these patterns (* and ?); [] = all");
  s.add_string_list("deny", {}, "never " + verb + " topics matching these patterns");
}

TopicSelection TopicSelection::from(const config::ParameterSet& p)
{
  TopicSelection t;
  t.namespaces = p.get_string_list("namespaces");
  t.allow = p.get_string_list("allow");
  t.deny = p.get_string_list("deny");
  try {
    t.filter();
  } catch (const TopicFilterError& e) {
    throw p.error(e.list(), e.what());
  }
  return t;
}

void TopicSelectionFlags::add_to(config::CommandLine& cl, const std::string& verb, const std::string& allow_example,
                                 const std::string& deny_example)
{
  cl.add_option("--namespaces", "NS,NS", verb + " only these namespaces ('/' = root-level topics)", &namespaces);
  cl.add_option("--allow", "PATTERN,PATTERN", verb + " only matching topics" + allow_example, &allow);
  cl.add_option("--deny", "PATTERN,PATTERN", "never " + verb + " matching topics" + deny_example, &deny);
}

void TopicSelectionFlags::apply(TopicSelection& selection) const
{
  if (!namespaces.empty()) selection.namespaces = split_list(namespaces);
  if (!allow.empty()) selection.allow = split_list(allow);
  if (!deny.empty()) selection.deny = split_list(deny);
  try {
    selection.filter();
  } catch (const TopicFilterError& e) {
    throw InputError("<command line>", "--" + e.list(), 0, e.what());
  }
}

}  // namespace curvetrack::recorder
