// The web UI's one page: HTML, style and script in one document built into the binary, so
// that it works with no network at all. It talks only to the JSON API of docs/api.md.
//
//   res.set_content(web::PageHtml(), "text/html; charset=utf-8");
#pragma once

#include <string>

namespace i2a::web {

const std::string& PageHtml();

}  // namespace i2a::web
