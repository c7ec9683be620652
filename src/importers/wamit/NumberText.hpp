#pragma once
// Numbers in metadata and messages: the shortest text that reads back as the same double (0.72, not
// 0.71999999999999997).
#include <string>

namespace ofreq::import::wamit {

std::string exactNumber(double x);

}  // namespace ofreq::import::wamit
