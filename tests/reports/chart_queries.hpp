#pragma once
// An SVG document read with libxml2, queried with XPath (prefix `svg`).
#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include <set>
#include <string>

namespace morphcheck::testing {

class Svg {
 public:
  explicit Svg(std::string text) : text_(std::move(text)) {
    doc_ = xmlReadMemory(text_.data(), static_cast<int>(text_.size()), "chart.svg", nullptr, XML_PARSE_NONET);
    if (doc_ == nullptr) return;
    ctx_ = xmlXPathNewContext(doc_);
    xmlXPathRegisterNs(ctx_, reinterpret_cast<const xmlChar*>("svg"),
                       reinterpret_cast<const xmlChar*>("http://www.w3.org/2000/svg"));
  }
  ~Svg() {
    if (ctx_ != nullptr) xmlXPathFreeContext(ctx_);
    if (doc_ != nullptr) xmlFreeDoc(doc_);
  }
  Svg(const Svg&) = delete;
  Svg& operator=(const Svg&) = delete;

  bool ok() const { return doc_ != nullptr; }
  const std::string& text() const { return text_; }

  /// How many nodes the expression selects (-1: it is not valid XPath).
  int count(const std::string& xpath) const {
    xmlXPathObjectPtr r = eval(xpath);
    if (r == nullptr) return -1;
    const int n = r->nodesetval == nullptr ? 0 : r->nodesetval->nodeNr;
    xmlXPathFreeObject(r);
    return n;
  }
  /// The string values of the selected nodes (attributes, texts).
  std::set<std::string> names(const std::string& xpath) const {
    std::set<std::string> out;
    xmlXPathObjectPtr r = eval(xpath);
    if (r == nullptr || r->nodesetval == nullptr) {
      if (r != nullptr) xmlXPathFreeObject(r);
      return out;
    }
    for (int i = 0; i < r->nodesetval->nodeNr; ++i) {
      xmlChar* v = xmlNodeGetContent(r->nodesetval->nodeTab[i]);
      out.insert(reinterpret_cast<const char*>(v));
      xmlFree(v);
    }
    xmlXPathFreeObject(r);
    return out;
  }

 private:
  xmlXPathObjectPtr eval(const std::string& xpath) const {
    if (ctx_ == nullptr) return nullptr;
    return xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), ctx_);
  }

  std::string text_;
  xmlDocPtr doc_ = nullptr;
  xmlXPathContextPtr ctx_ = nullptr;
};

}  // namespace morphcheck::testing
