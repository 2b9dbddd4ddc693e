touchgrasp_add_children()
