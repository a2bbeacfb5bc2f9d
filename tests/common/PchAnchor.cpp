// An empty source: the object library that owns a test folder's precompiled header needs one.
