# fuzz case: a mapping as a key; finish() called as<std::string>() on it (YAML::TypedBadConversion)
name: t
{x: 1}: 2
vessels:
  - name: a
