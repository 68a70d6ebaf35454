// A small XML reader for tests: elements with attributes, checked for well-formedness (every tag
// closed in order, attributes quoted, one root), text ignored. Enough for SVG figures and the
// header of VTK XML files (parse stops at a raw <AppendedData> block, whose offset it records).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace granvisc::test {

struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attr;
    std::vector<std::unique_ptr<XmlElement>> children;
    std::string text;  ///< concatenated character data directly inside

    /// Every descendant (and this) named `n`, in document order.
    void find_all(const std::string& n, std::vector<const XmlElement*>& out) const {
        if (name == n) out.push_back(this);
        for (const auto& c : children) c->find_all(n, out);
    }
    std::vector<const XmlElement*> all(const std::string& n) const {
        std::vector<const XmlElement*> v;
        find_all(n, v);
        return v;
    }
    /// The text of this element and of all its descendants.
    std::string all_text() const {
        std::string s = text;
        for (const auto& c : children) s += c->all_text();
        return s;
    }
};

struct XmlDocument {
    std::unique_ptr<XmlElement> root;
    std::size_t appended = std::string::npos;  ///< VTK: offset of the first byte after '_' of raw appended data
};

/// Parse; throws std::runtime_error with the position on malformed input.
inline XmlDocument parse_xml(const std::string& s) {
    XmlDocument doc;
    std::vector<XmlElement*> stack;
    std::size_t i = 0;
    auto fail = [&](const std::string& what) {
        throw std::runtime_error("XML: " + what + " at byte " + std::to_string(i));
    };
    auto decode = [](std::string v) {
        const std::pair<const char*, const char*> ents[] = {
            {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
        for (const auto& [e, c] : ents)
            for (std::size_t p = v.find(e); p != std::string::npos; p = v.find(e, p + 1))
                v.replace(p, std::string(e).size(), c);
        return v;
    };
    while (i < s.size()) {
        if (s[i] != '<') {
            const std::size_t e = s.find('<', i);
            const std::string t = s.substr(i, e == std::string::npos ? std::string::npos : e - i);
            if (stack.empty()) {
                if (t.find_first_not_of(" \t\r\n") != std::string::npos) fail("text outside the root");
            } else {
                stack.back()->text += decode(t);
            }
            if (e == std::string::npos) break;
            i = e;
            continue;
        }
        if (s.compare(i, 4, "<!--") == 0) {
            const std::size_t e = s.find("-->", i);
            if (e == std::string::npos) fail("unterminated comment");
            i = e + 3;
            continue;
        }
        if (s.compare(i, 2, "<?") == 0 || s.compare(i, 2, "<!") == 0) {
            const std::size_t e = s.find('>', i);
            if (e == std::string::npos) fail("unterminated declaration");
            i = e + 1;
            continue;
        }
        if (s.compare(i, 2, "</") == 0) {
            const std::size_t e = s.find('>', i);
            if (e == std::string::npos) fail("unterminated end tag");
            std::string n = s.substr(i + 2, e - i - 2);
            while (!n.empty() && (n.back() == ' ' || n.back() == '\n')) n.pop_back();
            if (stack.empty() || stack.back()->name != n)
                fail("</" + n + "> does not close <" + (stack.empty() ? "" : stack.back()->name) + ">");
            stack.pop_back();
            i = e + 1;
            continue;
        }
        // a start tag
        std::size_t j = i + 1;
        while (j < s.size() && s[j] != ' ' && s[j] != '>' && s[j] != '/' && s[j] != '\n' && s[j] != '\t') ++j;
        auto el = std::make_unique<XmlElement>();
        el->name = s.substr(i + 1, j - i - 1);
        if (el->name.empty()) fail("empty tag name");
        bool self_closing = false;
        while (true) {
            while (j < s.size() && (s[j] == ' ' || s[j] == '\n' || s[j] == '\t' || s[j] == '\r')) ++j;
            if (j >= s.size()) fail("unterminated tag <" + el->name);
            if (s[j] == '>') {
                ++j;
                break;
            }
            if (s.compare(j, 2, "/>") == 0) {
                self_closing = true;
                j += 2;
                break;
            }
            const std::size_t eq = s.find('=', j);
            if (eq == std::string::npos) fail("attribute without a value in <" + el->name);
            const std::string key = s.substr(j, eq - j);
            const char q = s[eq + 1];
            if (q != '"' && q != '\'') fail("unquoted attribute " + key + " in <" + el->name);
            const std::size_t end = s.find(q, eq + 2);
            if (end == std::string::npos) fail("unterminated attribute " + key);
            if (el->attr.count(key)) fail("duplicate attribute " + key + " in <" + el->name);
            el->attr[key] = decode(s.substr(eq + 2, end - eq - 2));
            j = end + 1;
        }
        XmlElement* raw = el.get();
        if (stack.empty()) {
            if (doc.root) fail("a second root element <" + el->name + ">");
            doc.root = std::move(el);
        } else {
            stack.back()->children.push_back(std::move(el));
        }
        i = j;
        if (!self_closing) stack.push_back(raw);
        if (raw->name == "AppendedData" && raw->attr["encoding"] == "raw") {  // VTK: binary until </AppendedData>
            const std::size_t u = s.find('_', i);
            if (u == std::string::npos) fail("AppendedData without '_'");
            doc.appended = u + 1;
            const std::size_t e = s.rfind("</AppendedData>");
            if (e == std::string::npos || e < u) fail("unterminated AppendedData");
            i = e;
        }
    }
    if (!stack.empty()) fail("<" + stack.back()->name + "> not closed");
    if (!doc.root) fail("no root element");
    return doc;
}

}  // namespace granvisc::test
