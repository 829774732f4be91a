# Translations are added by the targets that use them (see gui/ and core/).
