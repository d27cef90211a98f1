courier_test(cli_test courier::cli)
