# Widget tests (owned by the editor UI work).
