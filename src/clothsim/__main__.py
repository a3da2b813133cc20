from clothsim.cli.main import main

raise SystemExit(main())
