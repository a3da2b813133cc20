"""clothsim's fabric presets (src/clothsim/data/fabrics.csv), for the material menu; a test keeps them equal."""

PRESETS = (
    "cotton", "denim", "jersey", "knit", "rib-knit", "silk-like", "sweatshirt", "swimwear", "tablecloth", "blanket",
    "11oz-black-denim", "camel-ponte-roma", "gray-interlock", "ivory-rib-knit", "navy-sparkle-sweat",
    "pink-ribbon-brown", "royal-target", "tango-red-jet-set", "white-dots-on-blk", "white-swim-solid",
)  # fmt: skip
