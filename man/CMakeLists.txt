# Man pages are installed from here (see issue 8).
