# components/: see the folder's subdirectories.
